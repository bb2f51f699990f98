cmake_minimum_required(VERSION 3.20)

project(slughorn VERSION 0.1.0 LANGUAGES C CXX)

# ---------------------------------------------------------------------------
# Options
# ---------------------------------------------------------------------------
option(SLUGHORN_FREETYPE          "Build the FreeType backend (src/backends/freetype.cpp)" ON)
option(SLUGHORN_HARFBUZZ          "Build the HarfBuzz shaping backend (src/backends/harfbuzz.cpp; needs SLUGHORN_FREETYPE)" ON)
option(SLUGHORN_CAIRO             "Build the Cairo backend (src/backends/cairo.cpp)" ON)
option(SLUGHORN_SVG               "Build the SVG importer (src/svg/, parses XML with pugixml)" ON)
option(SLUGHORN_BUILD_OSGSLUG     "Build the osgSlug node-kit and osgdb_slug plugin (if present)" ON)
option(SLUGHORN_BUILD_TOOLS       "Build the slughorn command-line tool" ON)
option(SLUGHORN_BUILD_TESTS       "Build the GoogleTest suites and the install-consumer test" ON)
option(SLUGHORN_BUILD_BENCHMARKS  "Build the benchmarks in tests/bench" OFF)
option(SLUGHORN_BUILD_FUZZERS     "Build the libFuzzer harnesses in tests/fuzz (clang only)" OFF)
option(SLUGHORN_SANITIZE          "Build everything with AddressSanitizer + UBSan" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
  set_property(CACHE CMAKE_BUILD_TYPE PROPERTY STRINGS Debug Release RelWithDebInfo MinSizeRel)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

if(SLUGHORN_SANITIZE)
  set(SLUGHORN_SANITIZE_FLAGS
      -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_compile_options(${SLUGHORN_SANITIZE_FLAGS})
  add_link_options(${SLUGHORN_SANITIZE_FLAGS})
endif()

# Warnings for this project's own targets only. Link it PRIVATE as
#   target_link_libraries(<tgt> PRIVATE $<BUILD_INTERFACE:slughorn_warnings>)
# so it never becomes a requirement of installed consumers.
add_library(slughorn_warnings INTERFACE)
target_compile_options(slughorn_warnings INTERFACE
  $<$<COMPILE_LANG_AND_ID:CXX,GNU,Clang,AppleClang>:-Wall -Wextra -Wconversion -Wpedantic -Werror>
  $<$<COMPILE_LANG_AND_ID:C,GNU,Clang,AppleClang>:-Wall -Wextra -Wconversion -Wpedantic -Werror>)

if(SLUGHORN_BUILD_TESTS)
  enable_testing()
endif()

# ---------------------------------------------------------------------------
# Subprojects
# ---------------------------------------------------------------------------
add_subdirectory(slughorn)

if(SLUGHORN_BUILD_OSGSLUG)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/osgSlug/CMakeLists.txt)
    add_subdirectory(osgSlug)
  endif()
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/osgPlugins/CMakeLists.txt)
    add_subdirectory(osgPlugins)
  endif()
  if(SLUGHORN_BUILD_TOOLS AND SLUGHORN_FREETYPE AND SLUGHORN_CAIRO)
    add_subdirectory(examples)
  endif()
endif()

if(SLUGHORN_BUILD_TESTS OR SLUGHORN_BUILD_BENCHMARKS)
  add_subdirectory(tests)
endif()

if(SLUGHORN_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()
