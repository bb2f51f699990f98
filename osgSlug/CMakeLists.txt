# osgSlug: the OpenSceneGraph node-kit over slughorn (shared library, OSG style).

find_package(OpenSceneGraph 3.6 REQUIRED COMPONENTS osg osgDB osgUtil osgGA osgViewer osgText)
find_package(PkgConfig REQUIRED)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
# Text shaping (Font, Text) is slughorn's HarfBuzz backend.
if(NOT SLUGHORN_HARFBUZZ)
  message(FATAL_ERROR "osgSlug needs SLUGHORN_HARFBUZZ")
endif()

# Shaders are embedded: shaders/*.glsl become one generated source (OSGSLUG_SHADER_PATH
# overrides them at run time).
file(GLOB OSGSLUG_SHADER_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/shaders/*.glsl)
set(OSGSLUG_EMBEDDED_SHADERS ${CMAKE_CURRENT_BINARY_DIR}/EmbeddedShaders.cpp)
# The file list travels '|'-separated: a ';' would split the command line.
string(REPLACE ";" "|" OSGSLUG_SHADER_LIST "${OSGSLUG_SHADER_FILES}")
add_custom_command(
  OUTPUT ${OSGSLUG_EMBEDDED_SHADERS}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${OSGSLUG_EMBEDDED_SHADERS} -DINPUTS=${OSGSLUG_SHADER_LIST}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/EmbedShaders.cmake
  DEPENDS ${OSGSLUG_SHADER_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/cmake/EmbedShaders.cmake
  COMMENT "Embedding osgSlug shaders"
  VERBATIM)

set(OSGSLUG_SOURCES
  src/Atlas.cpp
  src/AtlasShapeBuffer.cpp
  src/AtlasTexture.cpp
  src/ContextPath.cpp
  src/EGLGraphicsContext.cpp
  src/Font.cpp
  src/FontCache.cpp
  src/FrameReadBack.cpp
  src/GL3LayerStore.cpp
  src/HeadlessRenderer.cpp
  src/Notify.cpp
  src/SSBOLayerStore.cpp
  src/ShaderFeatures.cpp
  src/ShaderLibrary.cpp
  src/ShaderRecords.cpp
  src/ShapeDrawable.cpp
  src/Text.cpp)
add_library(osgSlug SHARED ${OSGSLUG_SOURCES} ${OSGSLUG_EMBEDDED_SHADERS})
add_library(osgSlug::osgSlug ALIAS osgSlug)

target_include_directories(osgSlug PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  ${OPENSCENEGRAPH_INCLUDE_DIRS})
target_include_directories(osgSlug PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(osgSlug
  PUBLIC slughorn ${OPENSCENEGRAPH_LIBRARIES}
  PRIVATE PkgConfig::EGL $<BUILD_INTERFACE:slughorn_warnings>)
# OSG's headers are not -Wconversion clean; they are system headers here.
set_target_properties(osgSlug PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})

install(TARGETS osgSlug EXPORT osgSlugTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/osgSlug DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
# The fonts readFontFile() finds by name (DejaVu Sans is the default font), with their license.
install(FILES ${PROJECT_SOURCE_DIR}/data/DejaVuSans.ttf ${PROJECT_SOURCE_DIR}/data/DejaVuSansMono.ttf ${PROJECT_SOURCE_DIR}/data/LICENSE-DejaVu.txt
  DESTINATION ${CMAKE_INSTALL_DATADIR}/osgSlug/fonts)
target_compile_definitions(osgSlug PRIVATE
  OSGSLUG_INSTALLED_FONT_DIR="${CMAKE_INSTALL_FULL_DATADIR}/osgSlug/fonts"
  OSGSLUG_SOURCE_FONT_DIR="${PROJECT_SOURCE_DIR}/data")
install(EXPORT osgSlugTargets NAMESPACE osgSlug:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/osgSlug)
configure_package_config_file(cmake/osgSlugConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/osgSlugConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/osgSlug)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/osgSlugConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/osgSlugConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/osgSlugConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/osgSlug)
