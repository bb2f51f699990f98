# osgdb_serializers_osgslug: the osgDB object wrappers of osgSlug's scene classes, so that .osgt,
# .osgb and .osgx files hold osgSlug drawables, Texts and atlases. osgDB loads it by name when a
# file (or writeNodeFile) meets a class of the osgSlug namespace: from
# <dir>/osgPlugins-<OSG version>/ of a directory of OSG_LIBRARY_PATH, as it loads osgdb_slug.

add_library(osgdb_serializers_osgslug MODULE
  Atlas.cpp AtlasTexture.cpp PathProgram.cpp ShapeDrawable.cpp SubdividedDrawable.cpp Text.cpp StreamValues.cpp)
# AtlasTexture is not public API: its wrapper needs its header.
target_include_directories(osgdb_serializers_osgslug PRIVATE ${OPENSCENEGRAPH_INCLUDE_DIRS} ${PROJECT_SOURCE_DIR}/osgSlug/src)
target_link_libraries(osgdb_serializers_osgslug PRIVATE osgSlug ${OPENSCENEGRAPH_LIBRARIES} $<BUILD_INTERFACE:slughorn_warnings>)
set_target_properties(osgdb_serializers_osgslug PROPERTIES
  PREFIX ""
  LIBRARY_OUTPUT_DIRECTORY ${OSGDB_SLUG_OUTPUT_DIR}
  INSTALL_RPATH "$ORIGIN/..")
install(TARGETS osgdb_serializers_osgslug LIBRARY DESTINATION ${OSGDB_SLUG_INSTALL_DIR} COMPONENT osgdb_slug)
