# slughorn: the core library (no GL).

# Sources by part (src/<part>/), listed explicitly. Backend sources are added below, each only
# when its option is on.
set(SLUGHORN_CORE_SOURCES
  src/core/composite_shape.cpp
  src/core/contour_builder.cpp
  src/core/cubic_to_quadratic.cpp
  src/core/curve.cpp
  src/core/gradient.cpp
  src/core/key.cpp
  src/core/key_text.cpp
  src/core/matrix.cpp
  src/core/parallel_chunks.cpp
  src/core/shape.cpp
  src/core/utf8.cpp
  src/core/winding_overlaps.cpp)
set(SLUGHORN_ATLAS_SOURCES
  src/atlas/atlas.cpp
  src/atlas/curve_texels.cpp
  src/atlas/gradient_ramp.cpp
  src/atlas/shape_packer.cpp)
set(SLUGHORN_BANDS_SOURCES
  src/bands/band_block.cpp
  src/bands/band_builder.cpp
  src/bands/band_cells.cpp
  src/bands/band_count.cpp
  src/bands/band_splits.cpp
  src/bands/ray_walk.cpp)
set(SLUGHORN_RENDER_SOURCES
  src/render/composite_render.cpp
  src/render/exact_coverage.cpp
  src/render/render.cpp)
set(SLUGHORN_SERIAL_SOURCES
  src/serial/atlas_reader.cpp
  src/serial/atlas_writer.cpp
  src/serial/base64.cpp
  src/serial/container.cpp
  src/serial/content_digest.cpp
  src/serial/curve_runs.cpp
  src/serial/curve_texture.cpp
  src/serial/field.cpp
  src/serial/json_form.cpp
  src/serial/serial.cpp
  src/serial/shape_check.cpp
  src/serial/shape_table.cpp
  src/serial/upstream.cpp
  src/serial/upstream_gradient.cpp)
set(SLUGHORN_CANVAS_SOURCES
  src/canvas/arc_quadratics.cpp
  src/canvas/canvas.cpp
  src/canvas/canvas_gradient.cpp
  src/canvas/canvas_text.cpp
  src/canvas/path.cpp
  src/canvas/path_sampler.cpp
  src/canvas/stroke_outline.cpp)
set(SLUGHORN_TEXT_SOURCES
  src/text/bidi.cpp
  src/text/line_breaks.cpp
  src/text/text_layout.cpp)
set(SLUGHORN_SOURCES
  ${SLUGHORN_CORE_SOURCES} ${SLUGHORN_ATLAS_SOURCES} ${SLUGHORN_BANDS_SOURCES}
  ${SLUGHORN_RENDER_SOURCES} ${SLUGHORN_SERIAL_SOURCES} ${SLUGHORN_CANVAS_SOURCES}
  ${SLUGHORN_TEXT_SOURCES} src/backends/colr_table.cpp)

# Public headers: declarations in include/slughorn/, internal headers that installed headers need
# in detail/, the single-translation-unit implementations in impl/.
file(GLOB SLUGHORN_PUBLIC_HEADERS CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/include/slughorn/*.hpp
  ${CMAKE_CURRENT_SOURCE_DIR}/include/slughorn/detail/*.hpp
  ${CMAKE_CURRENT_SOURCE_DIR}/include/slughorn/impl/*.hpp)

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

# Text layout (src/text/): the bidi algorithm (FriBiDi) and line breaking (libunibreak). Their
# headers stay private; a static slughorn still links them, so slughornConfig finds them too.
# GLOBAL: the tests check the bidi order against FriBiDi's own.
find_package(PkgConfig REQUIRED)
pkg_check_modules(FRIBIDI REQUIRED IMPORTED_TARGET GLOBAL fribidi)
pkg_check_modules(UNIBREAK REQUIRED IMPORTED_TARGET libunibreak)
target_link_libraries(slughorn PRIVATE PkgConfig::FRIBIDI PkgConfig::UNIBREAK)

# --- FreeType backend ---------------------------------------------------------
# PUBLIC: slughorn/freetype.hpp takes FT_Face in its API.
if(SLUGHORN_FREETYPE)
  find_package(Freetype REQUIRED)
  target_sources(slughorn PRIVATE src/backends/freetype.cpp)
  target_link_libraries(slughorn PUBLIC Freetype::Freetype)
  target_compile_definitions(slughorn PUBLIC SLUGHORN_HAS_FREETYPE=1)
endif()

# --- HarfBuzz backend (shaping over a FreeType face) ------------------------------
# PRIVATE: slughorn/harfbuzz.hpp keeps HarfBuzz out; a static slughorn still links it, so
# slughornConfig finds it too.
if(SLUGHORN_HARFBUZZ)
  if(NOT SLUGHORN_FREETYPE)
    message(FATAL_ERROR "SLUGHORN_HARFBUZZ needs SLUGHORN_FREETYPE")
  endif()
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(HARFBUZZ REQUIRED IMPORTED_TARGET GLOBAL harfbuzz)
  target_sources(slughorn PRIVATE src/backends/harfbuzz.cpp)
  target_link_libraries(slughorn PRIVATE PkgConfig::HARFBUZZ)
  target_compile_definitions(slughorn PUBLIC SLUGHORN_HAS_HARFBUZZ=1)
endif()

# --- Cairo backend ------------------------------------------------------------
# PUBLIC: slughorn/cairo.hpp takes cairo_t* in its API. Cairo is also the PNG writer.
if(SLUGHORN_CAIRO)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
  target_sources(slughorn PRIVATE src/backends/cairo.cpp)
  target_link_libraries(slughorn PUBLIC PkgConfig::CAIRO)
  target_compile_definitions(slughorn PUBLIC SLUGHORN_HAS_CAIRO=1)
endif()

# --- SVG importer (src/svg/) ------------------------------------------------------
# PRIVATE: slughorn/svg.hpp keeps pugixml out; a static slughorn still links it, so
# slughornConfig finds it too.
if(SLUGHORN_SVG)
  find_package(pugixml REQUIRED)
  target_sources(slughorn PRIVATE
    src/svg/color_value.cpp
    src/svg/dash_pattern.cpp
    src/svg/elliptical_arc.cpp
    src/svg/gradient_paint.cpp
    src/svg/length_value.cpp
    src/svg/number_scanner.cpp
    src/svg/path_data.cpp
    src/svg/path_replay.cpp
    src/svg/shape_paths.cpp
    src/svg/source_lines.cpp
    src/svg/style_cascade.cpp
    src/svg/style_sheet.cpp
    src/svg/svg_import.cpp
    src/svg/transform_list.cpp
    src/svg/viewport.cpp
    src/svg/tree_walker.cpp)
  target_link_libraries(slughorn PRIVATE pugixml::pugixml)
  target_compile_definitions(slughorn PUBLIC SLUGHORN_HAS_SVG=1)
endif()

# --- Units that depend on values being rounded to float -------------------------
# g++ 12 at -O2 can delete double -> float -> double round trips during SLP
# vectorization (e.g. Vec{double(float(x)), double(float(y))} loses the rounding).
# These files rely on values rounded to float, so compile them without it.
# Extend this list (paths relative to slughorn/) when another unit needs it.
set(SLUGHORN_FLOAT_EXACT_SOURCES
  src/atlas/atlas.cpp
  src/atlas/curve_texels.cpp
  src/core/shape.cpp
  src/render/exact_coverage.cpp)
set_property(SOURCE ${SLUGHORN_FLOAT_EXACT_SOURCES}
  APPEND PROPERTY COMPILE_OPTIONS $<$<CXX_COMPILER_ID:GNU>:-fno-tree-slp-vectorize>)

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
# MIT asks that the notice travel with every copy, installed ones included.
install(FILES ${PROJECT_SOURCE_DIR}/LICENSE DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/slughorn)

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
