# slughorn: the core library (no GL).

file(GLOB SLUGHORN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# Backend sources are only compiled when their option is on.
list(REMOVE_ITEM SLUGHORN_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/src/freetype.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/cairo.cpp)

file(GLOB SLUGHORN_PUBLIC_HEADERS CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/include/slughorn/*.hpp)

if(NOT SLUGHORN_SOURCES)
  # Keeps the library target valid while the tree is still being filled in.
  set(SLUGHORN_EMPTY_SOURCE ${CMAKE_CURRENT_BINARY_DIR}/slughorn_empty.cpp)
  file(WRITE ${SLUGHORN_EMPTY_SOURCE} "// generated: slughorn has no sources yet\n")
  list(APPEND SLUGHORN_SOURCES ${SLUGHORN_EMPTY_SOURCE})
endif()

add_library(slughorn STATIC ${SLUGHORN_SOURCES} ${SLUGHORN_PUBLIC_HEADERS})
add_library(slughorn::slughorn ALIAS slughorn)

target_compile_features(slughorn PUBLIC cxx_std_20)
target_include_directories(slughorn PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(slughorn PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(slughorn PRIVATE $<BUILD_INTERFACE:slughorn_warnings>)
set_target_properties(slughorn PROPERTIES
  VERSION ${PROJECT_VERSION}
  EXPORT_NAME slughorn)

# --- Threads: Atlas::build() packs large atlases on several threads ---------------
find_package(Threads REQUIRED)
target_link_libraries(slughorn PUBLIC Threads::Threads)

# --- GLM (header-only; public headers such as render.hpp may include it) ----
find_package(glm CONFIG QUIET)
if(TARGET glm::glm)
  target_link_libraries(slughorn PUBLIC glm::glm)
  set(SLUGHORN_GLM_FROM_CONFIG ON)
else()
  find_path(GLM_INCLUDE_DIR glm/glm.hpp REQUIRED)
  target_include_directories(slughorn SYSTEM PUBLIC $<BUILD_INTERFACE:${GLM_INCLUDE_DIR}>)
  set(SLUGHORN_GLM_FROM_CONFIG OFF)
endif()

# --- nlohmann JSON (header-only; serialization only, never in a public header) -----
# BUILD_INTERFACE keeps it out of the exported link interface: installed consumers need nothing.
find_package(nlohmann_json 3 REQUIRED)
target_link_libraries(slughorn PRIVATE $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)

# --- FreeType backend ---------------------------------------------------------
# PUBLIC: slughorn/freetype.hpp takes FT_Face in its API.
if(SLUGHORN_FREETYPE)
  find_package(Freetype REQUIRED)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/src/freetype.cpp)
    target_sources(slughorn PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src/freetype.cpp)
  endif()
  target_link_libraries(slughorn PUBLIC Freetype::Freetype)
  target_compile_definitions(slughorn PUBLIC SLUGHORN_HAS_FREETYPE=1)
endif()

# --- Cairo backend ------------------------------------------------------------
# PUBLIC: slughorn/cairo.hpp takes cairo_t* in its API. Cairo is also the PNG writer.
if(SLUGHORN_CAIRO)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/src/cairo.cpp)
    target_sources(slughorn PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src/cairo.cpp)
  endif()
  target_link_libraries(slughorn PUBLIC PkgConfig::CAIRO)
  target_compile_definitions(slughorn PUBLIC SLUGHORN_HAS_CAIRO=1)
endif()

# --- Units that depend on values being rounded to float -------------------------
# g++ 12 at -O2 can delete double -> float -> double round trips during SLP
# vectorization (e.g. Vec{double(float(x)), double(float(y))} loses the rounding).
# These files rely on values rounded to float, so compile them without it.
# Extend this list (paths relative to slughorn/) when another unit needs it.
set(SLUGHORN_FLOAT_EXACT_SOURCES
  src/atlas.cpp
  src/shape.cpp
  src/exact_coverage.cpp)
foreach(_src IN LISTS SLUGHORN_FLOAT_EXACT_SOURCES)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${_src})
    set_property(SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/${_src}
      APPEND PROPERTY COMPILE_OPTIONS $<$<CXX_COMPILER_ID:GNU>:-fno-tree-slp-vectorize>)
  endif()
endforeach()

# ---------------------------------------------------------------------------
# Tools
# ---------------------------------------------------------------------------
if(SLUGHORN_BUILD_TOOLS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tools/CMakeLists.txt)
  add_subdirectory(tools)
endif()

# ---------------------------------------------------------------------------
# Install + CMake package
# ---------------------------------------------------------------------------
install(TARGETS slughorn
  EXPORT slughornTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/include/slughorn
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
  FILES_MATCHING PATTERN "*.hpp")

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/FORMAT.md)
  install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/FORMAT.md
    DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/slughorn)
endif()

set(SLUGHORN_CMAKE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/slughorn)

install(EXPORT slughornTargets
  FILE slughornTargets.cmake
  NAMESPACE slughorn::
  DESTINATION ${SLUGHORN_CMAKE_INSTALL_DIR})

configure_package_config_file(
  ${CMAKE_CURRENT_SOURCE_DIR}/cmake/slughornConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/slughornConfig.cmake
  INSTALL_DESTINATION ${SLUGHORN_CMAKE_INSTALL_DIR})

write_basic_package_version_file(
  ${CMAKE_CURRENT_BINARY_DIR}/slughornConfigVersion.cmake
  VERSION ${PROJECT_VERSION}
  COMPATIBILITY SameMajorVersion)

install(FILES
  ${CMAKE_CURRENT_BINARY_DIR}/slughornConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/slughornConfigVersion.cmake
  DESTINATION ${SLUGHORN_CMAKE_INSTALL_DIR})
