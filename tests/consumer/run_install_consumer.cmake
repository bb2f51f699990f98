# Run by ctest (test "install_consumer") as `cmake -P`:
#   1. cmake --install <BUILD_DIR> --prefix <WORK_DIR>/prefix
#   2. configure tests/consumer against that prefix in <WORK_DIR>/build
#   3. build it, 4. run it (and the osgSlug consumer, WITH_OSGSLUG) and require exit status 0.
# WORK_DIR is wiped first so every run starts clean. No network is used.
cmake_minimum_required(VERSION 3.20)

foreach(_var BUILD_DIR WORK_DIR CONSUMER_SOURCE_DIR GENERATOR CXX_COMPILER)
  if(NOT DEFINED ${_var} OR "${${_var}}" STREQUAL "")
    message(FATAL_ERROR "install_consumer: ${_var} is not set")
  endif()
endforeach()
if(NOT BUILD_TYPE)
  set(BUILD_TYPE RelWithDebInfo)
endif()

set(_prefix ${WORK_DIR}/prefix)
set(_build ${WORK_DIR}/build)
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${_prefix} ${_build})

function(run_step name)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE _rc)
  if(NOT _rc EQUAL 0)
    message(FATAL_ERROR "install_consumer: step '${name}' failed (${_rc}): ${ARGN}")
  endif()
endfunction()

run_step(install
  ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${_prefix} --config ${BUILD_TYPE})

set(_configure_args
  -S ${CONSUMER_SOURCE_DIR} -B ${_build} -G ${GENERATOR}
  -DCMAKE_CXX_COMPILER=${CXX_COMPILER}
  -DCMAKE_PREFIX_PATH=${_prefix}
  -DCMAKE_BUILD_TYPE=${BUILD_TYPE}
  # Only the installed package may be found, never the build tree.
  -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF)
if(WITH_OSGSLUG)
  list(APPEND _configure_args -DWITH_OSGSLUG=ON)
endif()
if(C_COMPILER)
  list(APPEND _configure_args -DCMAKE_C_COMPILER=${C_COMPILER})
endif()
if(SANITIZE)
  # The installed static library was built with sanitizers; the consumer must link them.
  set(_san "-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all")
  list(APPEND _configure_args
    "-DCMAKE_CXX_FLAGS=${_san}" "-DCMAKE_EXE_LINKER_FLAGS=${_san}")
endif()
run_step(configure ${CMAKE_COMMAND} ${_configure_args})
run_step(build ${CMAKE_COMMAND} --build ${_build} --config ${BUILD_TYPE})

set(_exe ${_build}/bin/slughorn_consumer${CMAKE_EXECUTABLE_SUFFIX})
if(NOT EXISTS ${_exe})
  message(FATAL_ERROR "install_consumer: ${_exe} was not built")
endif()
run_step(run ${_exe})
if(WITH_OSGSLUG)
  # The shared osgSlug library is found through the install's RPATH-free lib dir.
  run_step(run_osgslug ${CMAKE_COMMAND} -E env "LD_LIBRARY_PATH=${_prefix}/lib" ${_build}/bin/osgslug_consumer${CMAKE_EXECUTABLE_SUFFIX})
endif()
message(STATUS "install_consumer: OK (${_prefix})")
