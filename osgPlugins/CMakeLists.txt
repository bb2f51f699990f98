# osgDB plugins. osgDB looks for <dir>/osgPlugins-<OSG version>/osgdb_<name>.so in every
# directory of OSG_LIBRARY_PATH, so the modules go to build/lib/osgPlugins-3.6.5/ (and
# <prefix>/<libdir>/osgPlugins-3.6.5/ when installed); see README "The osgDB plugin".

find_package(OpenSceneGraph 3.6 REQUIRED COMPONENTS osg osgDB)

set(OSGDB_SLUG_PLUGIN_DIR osgPlugins-${OPENSCENEGRAPH_VERSION})
set(OSGDB_SLUG_OUTPUT_DIR ${CMAKE_BINARY_DIR}/lib/${OSGDB_SLUG_PLUGIN_DIR})
set(OSGDB_SLUG_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/${OSGDB_SLUG_PLUGIN_DIR})

# The ReaderWriter of .slug and .slugb files.
add_subdirectory(osgdb_slug)
# The object wrappers of osgSlug's classes (.osgt, .osgb, .osgx scenes).
add_subdirectory(osgdb_serializers_osgslug)
