# Demos: each renders headless through an EGL pbuffer and writes a PNG.
add_library(osgslug_example_view STATIC headless_view.cpp)
target_link_libraries(osgslug_example_view PUBLIC osgSlug PRIVATE $<BUILD_INTERFACE:slughorn_warnings>)

foreach(_example osgslug-demo osgslug-render)
  add_executable(${_example} ${_example}.cpp)
  target_link_libraries(${_example} PRIVATE osgslug_example_view $<BUILD_INTERFACE:slughorn_warnings>)
  target_compile_definitions(${_example} PRIVATE SLUGHORN_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
endforeach()
