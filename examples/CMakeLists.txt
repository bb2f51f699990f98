# Demos: each renders headless through an EGL pbuffer and writes a PNG.
add_library(osgslug_example_view STATIC headless_view.cpp)
target_link_libraries(osgslug_example_view PUBLIC osgSlug PRIVATE $<BUILD_INTERFACE:slughorn_warnings>)

foreach(_example osgslug-demo osgslug-render osgslug-text-port osgslug-simple osgslug-canvas osgslug-emoji
    osgslug-debug osgslug-clock osgslug-ssbo osgslug-text osgslug-subdivided osgslug-perspective)
  add_executable(${_example} ${_example}.cpp)
  target_link_libraries(${_example} PRIVATE osgslug_example_view $<BUILD_INTERFACE:slughorn_warnings>)
  target_compile_definitions(${_example} PRIVATE SLUGHORN_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
endforeach()

# The osgText port renders its scene (the checks of its layout are tests/osgSlug/test_text_port.cpp).
if(SLUGHORN_BUILD_TESTS)
  add_test(NAME example_osgslug_text_port COMMAND osgslug-text-port ${CMAKE_CURRENT_BINARY_DIR}/text-port.png --size 256)
  set_tests_properties(example_osgslug_text_port PROPERTIES LABELS gl TIMEOUT 300 RESOURCE_LOCK gl)
endif()

# The raw-GL example links no OSG: slughorn, EGL, libOpenGL, and Cairo for the PNG.
if(SLUGHORN_FREETYPE AND SLUGHORN_CAIRO)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(SLUGHORN_GL_EXAMPLE REQUIRED IMPORTED_TARGET egl opengl)
  add_executable(slughorn-gl slughorn-gl.cpp)
  target_link_libraries(slughorn-gl PRIVATE slughorn PkgConfig::SLUGHORN_GL_EXAMPLE $<BUILD_INTERFACE:slughorn_warnings>)
  target_compile_definitions(slughorn-gl PRIVATE SLUGHORN_DATA_DIR="${PROJECT_SOURCE_DIR}/data" SLUGHORN_SHADER_DIR="${PROJECT_SOURCE_DIR}/shaders")
endif()

# The gallery's contact sheet (./build.sh gallery): the demos' PNGs in the CLI's labelled grid.
set(_tools ${PROJECT_SOURCE_DIR}/slughorn/tools)
add_executable(slughorn-gallery gallery/gallery.cpp ${_tools}/arguments.cpp ${_tools}/contact_sheet.cpp ${_tools}/png_writer.cpp)
target_include_directories(slughorn-gallery PRIVATE ${_tools})
target_link_libraries(slughorn-gallery PRIVATE slughorn $<BUILD_INTERFACE:slughorn_warnings>)
