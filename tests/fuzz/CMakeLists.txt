# libFuzzer harnesses (SLUGHORN_BUILD_FUZZERS, clang only): ./build.sh fuzz builds them in
# build-fuzz/ with the whole project instrumented (-fsanitize=fuzzer-no-link,address,undefined).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "SLUGHORN_BUILD_FUZZERS needs clang (configure with CXX=clang++-14); "
    "the default test suite has a mutation test that runs with any compiler")
endif()

# slughorn_fuzz_<name> from fuzz_<name>.cpp, linked with libFuzzer's driver.
function(slughorn_add_fuzzer name)
  add_executable(slughorn_fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(slughorn_fuzz_${name} PRIVATE slughorn $<BUILD_INTERFACE:slughorn_warnings>)
  target_link_options(slughorn_fuzz_${name} PRIVATE -fsanitize=fuzzer)
endfunction()

slughorn_add_fuzzer(read)
slughorn_add_fuzzer(text_layout)
slughorn_add_fuzzer(font)
slughorn_add_fuzzer(canvas)

if(SLUGHORN_SVG)
  slughorn_add_fuzzer(svg)
endif()

# The osgdb_slug plugin's readNode, its code linked in: only where osgSlug is built
# (SLUGHORN_BUILD_OSGSLUG; build.sh's configure_fuzz says when).
if(TARGET osgdb_slug_objects)
  slughorn_add_fuzzer(plugin)
  target_link_libraries(slughorn_fuzz_plugin PRIVATE osgdb_slug_objects)
endif()
