# The demos' tests: each demo runs headless at a small size and demo_compare checks its PNGs
# against the CPU renderer's image of the same scene (flat scenes: the demo's --cpu) or against a
# committed reference image in reference/ (animation frames, tilted, curved and debug scenes).
# To regenerate the references after an intended change: SLUGHORN_UPDATE_REFERENCES=1 ctest -L demo,
# then look at every image before committing it.
add_executable(demo_compare demo_compare.cpp)
# osgSlug only for its OpenSceneGraph usage requirements (osgDB reads the PNGs).
target_link_libraries(demo_compare PRIVATE osgSlug $<BUILD_INTERFACE:slughorn_warnings>)

# demo_test(<demo> [CPU] [FRAMES n] [TOLERANCE n] [NAME name] [ARGS ...]): runs
# `<demo> out.png --size 256 ARGS`; NAME (default: the demo) names the test and its images.
function(demo_test demo)
  cmake_parse_arguments(T "CPU" "FRAMES;TOLERANCE;NAME" "ARGS" ${ARGN})
  if(NOT T_TOLERANCE)
    set(T_TOLERANCE 2)
  endif()
  if(NOT T_NAME)
    set(T_NAME ${demo})
  endif()
  set(out "${CMAKE_CURRENT_BINARY_DIR}/${T_NAME}.png")
  set(run "'$<TARGET_FILE:${demo}>' '${out}' --size 256")
  foreach(_arg IN LISTS T_ARGS)
    string(APPEND run " '${_arg}'")
  endforeach()
  if(T_CPU)
    string(APPEND run " --cpu '${CMAKE_CURRENT_BINARY_DIR}/${T_NAME}-cpu.png'")
    set(pairs "'${out}' '${CMAKE_CURRENT_BINARY_DIR}/${T_NAME}-cpu.png'")
  elseif(T_FRAMES)
    string(APPEND run " --frames ${T_FRAMES}")
    set(pairs "")
    math(EXPR _last "${T_FRAMES} - 1")
    foreach(_frame RANGE ${_last})
      string(APPEND pairs " '${CMAKE_CURRENT_BINARY_DIR}/${T_NAME}-${_frame}.png' '${CMAKE_CURRENT_SOURCE_DIR}/reference/${T_NAME}-${_frame}.png'")
    endforeach()
  else()
    set(pairs "'${out}' '${CMAKE_CURRENT_SOURCE_DIR}/reference/${T_NAME}.png'")
  endif()
  add_test(NAME demo_${T_NAME} COMMAND sh -c "${run} && '$<TARGET_FILE:demo_compare>' --tolerance ${T_TOLERANCE} ${pairs}")
  set_tests_properties(demo_${T_NAME} PROPERTIES LABELS "gl;demo" TIMEOUT 120 RESOURCE_LOCK gl)
endfunction()

demo_test(osgslug-simple CPU)
demo_test(osgslug-canvas CPU)
demo_test(osgslug-emoji CPU)
demo_test(osgslug-debug)
demo_test(osgslug-clock FRAMES 3)
demo_test(osgslug-ssbo FRAMES 3)

# The raw-GL example draws at its own fixed size.
if(TARGET slughorn-gl)
  set(_gl "${CMAKE_CURRENT_BINARY_DIR}/slughorn-gl")
  add_test(NAME demo_slughorn-gl COMMAND sh -c "'$<TARGET_FILE:slughorn-gl>' '${_gl}.png' --cpu '${_gl}-cpu.png' && '$<TARGET_FILE:demo_compare>' '${_gl}.png' '${_gl}-cpu.png'")
  set_tests_properties(demo_slughorn-gl PROPERTIES LABELS "gl;demo" TIMEOUT 120 RESOURCE_LOCK gl)
endif()
demo_test(osgslug-text)
demo_test(osgslug-subdivided)
demo_test(osgslug-perspective)
demo_test(osgslug-demo CPU)
demo_test(osgslug-demo CPU ARGS --gl3 NAME osgslug-demo-gl3)
