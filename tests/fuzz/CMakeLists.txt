# libFuzzer harnesses (SLUGHORN_BUILD_FUZZERS, clang only): ./build.sh fuzz builds them in
# build-fuzz/ with the whole project instrumented (-fsanitize=fuzzer-no-link,address,undefined).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "SLUGHORN_BUILD_FUZZERS needs clang (configure with CXX=clang++-14); "
    "the default test suite has a mutation test that runs with any compiler")
endif()

add_executable(slughorn_fuzz_read fuzz_read.cpp)
target_link_libraries(slughorn_fuzz_read PRIVATE slughorn $<BUILD_INTERFACE:slughorn_warnings>)
target_link_options(slughorn_fuzz_read PRIVATE -fsanitize=fuzzer)

add_executable(slughorn_fuzz_text_layout fuzz_text_layout.cpp)
target_link_libraries(slughorn_fuzz_text_layout PRIVATE slughorn $<BUILD_INTERFACE:slughorn_warnings>)
target_link_options(slughorn_fuzz_text_layout PRIVATE -fsanitize=fuzzer)

add_executable(slughorn_fuzz_font fuzz_font.cpp)
target_link_libraries(slughorn_fuzz_font PRIVATE slughorn $<BUILD_INTERFACE:slughorn_warnings>)
target_link_options(slughorn_fuzz_font PRIVATE -fsanitize=fuzzer)

add_executable(slughorn_fuzz_canvas fuzz_canvas.cpp)
target_link_libraries(slughorn_fuzz_canvas PRIVATE slughorn $<BUILD_INTERFACE:slughorn_warnings>)
target_link_options(slughorn_fuzz_canvas PRIVATE -fsanitize=fuzzer)

if(SLUGHORN_SVG)
  add_executable(slughorn_fuzz_svg fuzz_svg.cpp)
  target_link_libraries(slughorn_fuzz_svg PRIVATE slughorn $<BUILD_INTERFACE:slughorn_warnings>)
  target_link_options(slughorn_fuzz_svg PRIVATE -fsanitize=fuzzer)
endif()
