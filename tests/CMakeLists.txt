# Tests and benchmarks.
#   slughorn_tests    GoogleTest suite from tests/slughorn/*.cpp
#   install_consumer  installs the build and compiles tests/consumer against it
#   public_headers_standalone  compiles each public header alone (tests/headers)
#   readme_tests      README.md's names against the real ones (tests/readme)
#   tests/bench       benchmarks (SLUGHORN_BUILD_BENCHMARKS)
#
#   slughorn_stress   numerical stability stress families, CPU (tests/stress/*.cpp)
#   osgSlug_stress    the same through the GPU shader (tests/stress/gl/*.cpp)
#
# Labels: tests labelled "stress" or "bench" are excluded from `./build.sh test`;
# `./build.sh stress` runs the "stress" label (quick subsets run in the default suites).

# The benches' measuring tools (tests/bench/measure): the CPU model of the shader's texture
# traffic, which the unit tests check too.
add_library(slughorn_bench_measure STATIC ${CMAKE_CURRENT_SOURCE_DIR}/bench/measure/shader_traffic.cpp)
target_link_libraries(slughorn_bench_measure PUBLIC slughorn PRIVATE $<BUILD_INTERFACE:slughorn_warnings>)

if(SLUGHORN_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)

  file(GLOB SLUGHORN_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/slughorn/*.cpp)
  # Suites of optional parts go only where those parts are built.
  if(NOT SLUGHORN_FREETYPE)
    list(FILTER SLUGHORN_TEST_SOURCES EXCLUDE REGEX "/test_(freetype[^/]*|canvas_text|serial_upstream)\\.cpp$")
  endif()
  if(NOT SLUGHORN_CAIRO)
    list(FILTER SLUGHORN_TEST_SOURCES EXCLUDE REGEX "/test_(cairo|serial_upstream_gradients)\\.cpp$")
  endif()
  if(NOT SLUGHORN_SVG)
    list(FILTER SLUGHORN_TEST_SOURCES EXCLUDE REGEX "/test_svg[^/]*\\.cpp$")
  endif()
  if(NOT TARGET slughorn_cli)
    list(FILTER SLUGHORN_TEST_SOURCES EXCLUDE REGEX "/test_cli[^/]*\\.cpp$")
  endif()
  if(SLUGHORN_TEST_SOURCES)
    add_executable(slughorn_tests ${SLUGHORN_TEST_SOURCES})
    target_link_libraries(slughorn_tests PRIVATE
      slughorn slughorn_bench_measure PkgConfig::FRIBIDI GTest::gtest_main $<BUILD_INTERFACE:slughorn_warnings>)
    target_compile_definitions(slughorn_tests PRIVATE
      SLUGHORN_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
    if(TARGET slughorn_cli)
      # test_cli*.cpp: the CLI's pure parts compiled in, and the built binary run.
      target_sources(slughorn_tests PRIVATE
        ${PROJECT_SOURCE_DIR}/slughorn/tools/contact_sheet.cpp
        ${PROJECT_SOURCE_DIR}/slughorn/tools/font_face.cpp
        ${PROJECT_SOURCE_DIR}/slughorn/tools/key_argument.cpp
        ${PROJECT_SOURCE_DIR}/slughorn/tools/png_writer.cpp)
      target_include_directories(slughorn_tests PRIVATE ${PROJECT_SOURCE_DIR}/slughorn/tools)
      add_dependencies(slughorn_tests slughorn_cli)
      target_compile_definitions(slughorn_tests PRIVATE SLUGHORN_CLI_PATH="$<TARGET_FILE:slughorn_cli>")
    endif()
    gtest_discover_tests(slughorn_tests
      WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
      DISCOVERY_TIMEOUT 60
      PROPERTIES LABELS unit TIMEOUT 300)
  endif()

  # The FreeType backend through the single-translation-unit pattern (user guide 6.1): its
  # implementation compiled in the program; the static library's copy is then never linked.
  if(SLUGHORN_FREETYPE AND NOT BUILD_SHARED_LIBS)
    add_executable(slughorn_freetype_single_tu ${CMAKE_CURRENT_SOURCE_DIR}/single_tu/main.cpp)
    target_link_libraries(slughorn_freetype_single_tu PRIVATE slughorn $<BUILD_INTERFACE:slughorn_warnings>)
    target_compile_definitions(slughorn_freetype_single_tu PRIVATE SLUGHORN_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
    add_test(NAME freetype_single_tu COMMAND slughorn_freetype_single_tu)
    set_tests_properties(freetype_single_tu PROPERTIES LABELS unit TIMEOUT 60)
  endif()

  add_subdirectory(headers)
  add_subdirectory(readme)
  if(TARGET osgslug-simple)
    add_subdirectory(examples)
  endif()

  # The committed test fonts are exactly what data/make_test_fonts.py generates (it needs
  # Debian's python3 with python3-fonttools).
  find_program(SLUGHORN_FONTTOOLS_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
  if(SLUGHORN_FONTTOOLS_PYTHON)
    add_test(NAME test_fonts_reproducible
      COMMAND ${SLUGHORN_FONTTOOLS_PYTHON} ${PROJECT_SOURCE_DIR}/data/make_test_fonts.py --check)
    set_tests_properties(test_fonts_reproducible PROPERTIES LABELS unit TIMEOUT 60)
  endif()

  # Stress families (issue 9): long runs, label "stress".
  file(GLOB SLUGHORN_STRESS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/stress/*.cpp)
  if(SLUGHORN_STRESS_SOURCES)
    add_executable(slughorn_stress ${SLUGHORN_STRESS_SOURCES})
    target_link_libraries(slughorn_stress PRIVATE
      slughorn GTest::gtest_main $<BUILD_INTERFACE:slughorn_warnings>)
    target_compile_definitions(slughorn_stress PRIVATE SLUGHORN_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
    gtest_discover_tests(slughorn_stress
      WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
      DISCOVERY_TIMEOUT 60
      PROPERTIES LABELS stress TIMEOUT 3600)
  endif()

  # Install the project into a scratch prefix and build a separate consumer
  # project against it with find_package(slughorn).
  add_test(NAME install_consumer
    COMMAND ${CMAKE_COMMAND}
      -DBUILD_DIR=${CMAKE_BINARY_DIR}
      -DWORK_DIR=${CMAKE_BINARY_DIR}/install_consumer
      -DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
      -DGENERATOR=${CMAKE_GENERATOR}
      -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
      -DC_COMPILER=${CMAKE_C_COMPILER}
      -DBUILD_TYPE=$<CONFIG>
      -DSANITIZE=${SLUGHORN_SANITIZE}
      -DWITH_OSGSLUG=$<TARGET_EXISTS:osgSlug>
      -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_install_consumer.cmake)
  set_tests_properties(install_consumer PROPERTIES
    LABELS install
    TIMEOUT 600
    RESOURCE_LOCK install_consumer)
endif()

if(SLUGHORN_BUILD_BENCHMARKS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
    add_subdirectory(bench)
  else()
    # Convention: tests/bench/<name>.cpp -> bin/slughorn_bench_<name>
    # (`./build.sh bench <name>` runs it). Google Benchmark supplies main().
    find_package(benchmark REQUIRED)
    file(GLOB SLUGHORN_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/*.cpp)
    foreach(_bench IN LISTS SLUGHORN_BENCH_SOURCES)
      get_filename_component(_name ${_bench} NAME_WE)
      add_executable(slughorn_bench_${_name} ${_bench})
      target_link_libraries(slughorn_bench_${_name} PRIVATE
        slughorn benchmark::benchmark_main $<BUILD_INTERFACE:slughorn_warnings>)
      target_compile_definitions(slughorn_bench_${_name} PRIVATE
        SLUGHORN_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
        SLUGHORN_BUILD_TYPE="$<IF:$<BOOL:$<CONFIG>>,$<CONFIG>,unspecified>")
    endforeach()
    # Table benchmarks: tests/bench/table/<name>.cpp -> bin/slughorn_bench_<name>, programs with
    # their own main() that print a table (and may write files); they also get osgSlug and
    # osgText (SLUGHORN_BENCH_GL=1) when osgSlug is built, to put the GPU path beside the others.
    # They compare against FreeType and Cairo, so they need both backends.
    file(GLOB SLUGHORN_TABLE_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/table/*.cpp)
    if(NOT SLUGHORN_FREETYPE OR NOT SLUGHORN_CAIRO)
      set(SLUGHORN_TABLE_BENCH_SOURCES)
    endif()
    # svg_icons compares the SVG importer with librsvg.
    if(NOT SLUGHORN_SVG)
      list(FILTER SLUGHORN_TABLE_BENCH_SOURCES EXCLUDE REGEX "/svg_icons\\.cpp$")
    endif()
    foreach(_bench IN LISTS SLUGHORN_TABLE_BENCH_SOURCES)
      get_filename_component(_name ${_bench} NAME_WE)
      add_executable(slughorn_bench_${_name} ${_bench})
      target_link_libraries(slughorn_bench_${_name} PRIVATE slughorn $<BUILD_INTERFACE:slughorn_warnings>)
      target_compile_definitions(slughorn_bench_${_name} PRIVATE
        SLUGHORN_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
        SLUGHORN_BUILD_TYPE="$<IF:$<BOOL:$<CONFIG>>,$<CONFIG>,unspecified>")
      if(TARGET osgSlug)
        find_package(OpenSceneGraph 3.6 REQUIRED COMPONENTS osgText)
        target_link_libraries(slughorn_bench_${_name} PRIVATE osgSlug ${OPENSCENEGRAPH_LIBRARIES})
        target_compile_definitions(slughorn_bench_${_name} PRIVATE SLUGHORN_BENCH_GL=1)
      endif()
    endforeach()
    # GL benchmarks: tests/bench/gl/<name>.cpp -> bin/slughorn_bench_gl_<name>, programs that
    # print a table (frame times need a GL context, not Google Benchmark's loop).
    if(TARGET osgSlug)
      find_package(OpenSceneGraph 3.6 REQUIRED COMPONENTS osgText)
      file(GLOB SLUGHORN_GL_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/gl/*.cpp)
      foreach(_bench IN LISTS SLUGHORN_GL_BENCH_SOURCES)
        get_filename_component(_name ${_bench} NAME_WE)
        add_executable(slughorn_bench_gl_${_name} ${_bench})
        target_link_libraries(slughorn_bench_gl_${_name} PRIVATE
          osgSlug slughorn_bench_measure ${OPENSCENEGRAPH_LIBRARIES} $<BUILD_INTERFACE:slughorn_warnings>)
        target_compile_definitions(slughorn_bench_gl_${_name} PRIVATE
          SLUGHORN_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
          SLUGHORN_BUILD_TYPE="$<IF:$<BOOL:$<CONFIG>>,$<CONFIG>,unspecified>")
      endforeach()
    endif()

    # A smoke run of every benchmark in the default suite (a few seconds each): they keep
    # building and running; their numbers come from `./build.sh bench`.
    if(SLUGHORN_BUILD_TESTS)
      set(_smoke_accuracy --out ${CMAKE_BINARY_DIR}/bench-smoke --sizes 8 --frames 1)
      set(_smoke_splits --pixels 8 --frames 1)
      set(_smoke_svg_icons --limit 4 --worst 2)
      foreach(_bench IN LISTS SLUGHORN_BENCH_SOURCES)
        get_filename_component(_name ${_bench} NAME_WE)
        add_test(NAME bench_smoke_${_name} COMMAND slughorn_bench_${_name} --benchmark_min_time=0)
        set_tests_properties(bench_smoke_${_name} PROPERTIES LABELS unit TIMEOUT 300)
      endforeach()
      foreach(_bench IN LISTS SLUGHORN_TABLE_BENCH_SOURCES)
        get_filename_component(_name ${_bench} NAME_WE)
        add_test(NAME bench_smoke_${_name} COMMAND slughorn_bench_${_name} ${_smoke_${_name}})
        set_tests_properties(bench_smoke_${_name} PROPERTIES LABELS unit TIMEOUT 300 RESOURCE_LOCK gl)
      endforeach()
      # The gradient spreads and focal points against librsvg (tests/slughorn/data/svg_gradients).
      if(TARGET slughorn_bench_svg_icons)
        add_test(NAME bench_smoke_svg_gradients COMMAND slughorn_bench_svg_icons --dir ${CMAKE_CURRENT_SOURCE_DIR}/slughorn/data/svg_gradients --sizes 48 --worst 0)
        set_tests_properties(bench_smoke_svg_gradients PROPERTIES LABELS unit TIMEOUT 300)
      endif()
      foreach(_bench IN LISTS SLUGHORN_GL_BENCH_SOURCES)
        get_filename_component(_name ${_bench} NAME_WE)
        add_test(NAME bench_smoke_gl_${_name} COMMAND slughorn_bench_gl_${_name} --frames 1 --size 64)
        set_tests_properties(bench_smoke_gl_${_name} PROPERTIES LABELS unit TIMEOUT 300 RESOURCE_LOCK gl)
      endforeach()
    endif()
  endif()
endif()

# GL tests: osgSlug rendered headless through EGL (llvmpipe in CI), compared with the CPU renderer,
# on debug contexts: a KHR_debug error message fails the test (osgSlug/gl_debug_check.hpp).
if(SLUGHORN_BUILD_TESTS AND TARGET osgSlug)
  file(GLOB OSGSLUG_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/osgSlug/*.cpp)
  if(NOT TARGET osgdb_slug)
    list(FILTER OSGSLUG_TEST_SOURCES EXCLUDE REGEX "/test_(plugin|scene_files)\\.cpp$")
  endif()
  # osgText: test_text_placement.cpp lays the same words out with it to compare positions.
  find_package(OpenSceneGraph 3.6 REQUIRED COMPONENTS osgText)
  add_executable(osgSlug_tests ${OSGSLUG_TEST_SOURCES})
  target_link_libraries(osgSlug_tests PRIVATE
    osgSlug PkgConfig::HARFBUZZ GTest::gtest_main ${OPENSCENEGRAPH_LIBRARIES} $<BUILD_INTERFACE:slughorn_warnings>)
  target_compile_definitions(osgSlug_tests PRIVATE SLUGHORN_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
    SLUGHORN_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/osgSlug/data"
    OSGSLUG_GL_DEBUG_ALLOWLIST="${CMAKE_CURRENT_SOURCE_DIR}/osgSlug/gl_debug_allowlist.txt")
  if(TARGET osgdb_slug)
    # test_plugin.cpp: the built plugin through osgDB, and the osgviewer / osgconv programs on it.
    find_program(OSGVIEWER_PROGRAM osgviewer)
    find_program(OSGCONV_PROGRAM osgconv)
    find_program(XVFB_RUN_PROGRAM xvfb-run)
    add_dependencies(osgSlug_tests osgdb_slug osgdb_serializers_osgslug)
    # Programs not built with sanitizers load the sanitized plugin only with the sanitizer's
    # runtime preloaded (ASan: and their own leaks are not ours to report; TSan: ./build.sh tsan's
    # flags, with GCC's libtsan, which clang finds too: clang 14's shared libclang_rt.tsan crashes
    # any program it is preloaded into here, /bin/true included, and libtsan serves its code).
    set(OSGDB_SLUG_PROGRAM_ENV "")
    if(SLUGHORN_SANITIZE)
      execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so
        OUTPUT_VARIABLE _asan_runtime OUTPUT_STRIP_TRAILING_WHITESPACE)
      set(OSGDB_SLUG_PROGRAM_ENV "LD_PRELOAD=${_asan_runtime} ASAN_OPTIONS=detect_leaks=0")
    elseif(CMAKE_CXX_FLAGS MATCHES "-fsanitize=thread")
      execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libtsan.so
        OUTPUT_VARIABLE _tsan_runtime OUTPUT_STRIP_TRAILING_WHITESPACE)
      set(OSGDB_SLUG_PROGRAM_ENV "LD_PRELOAD=${_tsan_runtime}")
    endif()
    target_compile_definitions(osgSlug_tests PRIVATE
      OSGDB_SLUG_PROGRAM_ENV="${OSGDB_SLUG_PROGRAM_ENV}"
      OSGDB_SLUG_LIBRARY_PATH="$<TARGET_FILE_DIR:osgdb_slug>/.."
      OSGVIEWER_PROGRAM="${OSGVIEWER_PROGRAM}"
      OSGCONV_PROGRAM="${OSGCONV_PROGRAM}"
      XVFB_RUN_PROGRAM="${XVFB_RUN_PROGRAM}"
      OSGVIEWER_CAPTURE_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/osgSlug/osgviewer_capture.sh"
      CMAKE_COMMAND_PATH="${CMAKE_COMMAND}"
      SLUGHORN_BUILD_DIR="${CMAKE_BINARY_DIR}"
      SLUGHORN_INSTALL_LIBDIR="${CMAKE_INSTALL_LIBDIR}")
  endif()
  gtest_discover_tests(osgSlug_tests
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS gl TIMEOUT 300 RESOURCE_LOCK gl)
  # The drawable-path fallback on a GL 3.3 compatibility context without storage buffers
  # (llvmpipe told to offer only that), in the library and through the plugin's path=auto; the
  # tests skip themselves without these variables.
  add_test(NAME osgSlug_gl33_fallback COMMAND osgSlug_tests --gtest_filter=DrawPathFallback.*:PluginPathFallback.*)
  set_tests_properties(osgSlug_gl33_fallback PROPERTIES
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    ENVIRONMENT "MESA_GL_VERSION_OVERRIDE=3.3COMPAT;MESA_GLSL_VERSION_OVERRIDE=330;MESA_EXTENSION_OVERRIDE=-GL_ARB_shader_storage_buffer_object"
    LABELS gl TIMEOUT 300 RESOURCE_LOCK gl)

  file(GLOB OSGSLUG_STRESS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/stress/gl/*.cpp)
  if(OSGSLUG_STRESS_SOURCES)
    # The GL tests' renderer with its KHR_debug check (osgSlug/gl_debug_check.hpp) too.
    add_executable(osgSlug_stress ${OSGSLUG_STRESS_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/osgSlug/gl_debug_check.cpp)
    target_link_libraries(osgSlug_stress PRIVATE
      osgSlug GTest::gtest_main $<BUILD_INTERFACE:slughorn_warnings>)
    target_compile_definitions(osgSlug_stress PRIVATE SLUGHORN_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
      OSGSLUG_GL_DEBUG_ALLOWLIST="${CMAKE_CURRENT_SOURCE_DIR}/osgSlug/gl_debug_allowlist.txt")
    gtest_discover_tests(osgSlug_stress
      WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
      DISCOVERY_TIMEOUT 60
      PROPERTIES LABELS stress TIMEOUT 3600 RESOURCE_LOCK gl)
  endif()
endif()
