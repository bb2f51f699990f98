# osgdb_slug: the osgDB ReaderWriter for .slug and .slugb, with osgdb_slugb.so as a second name
# (a symbolic link) for the .slugb extension.

# The plugin's code as objects: the module, and programs that link the reader in instead of
# loading it (tests/fuzz/fuzz_plugin.cpp; REGISTER_OSGPLUGIN registers it with osgDB's Registry
# as the program starts).
add_library(osgdb_slug_objects OBJECT ReaderWriterSlug.cpp AtlasPicture.cpp OptionWords.cpp PluginOptions.cpp SceneLayout.cpp)
target_include_directories(osgdb_slug_objects PRIVATE ${OPENSCENEGRAPH_INCLUDE_DIRS})
target_link_libraries(osgdb_slug_objects PUBLIC osgSlug ${OPENSCENEGRAPH_LIBRARIES} PRIVATE $<BUILD_INTERFACE:slughorn_warnings>)

add_library(osgdb_slug MODULE)
target_link_libraries(osgdb_slug PRIVATE osgdb_slug_objects)
set_target_properties(osgdb_slug PROPERTIES
  PREFIX ""
  LIBRARY_OUTPUT_DIRECTORY ${OSGDB_SLUG_OUTPUT_DIR}
  # Installed, libosgSlug.so is one directory up.
  INSTALL_RPATH "$ORIGIN/..")

add_custom_command(TARGET osgdb_slug POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E create_symlink $<TARGET_FILE_NAME:osgdb_slug> osgdb_slugb.so
  WORKING_DIRECTORY ${OSGDB_SLUG_OUTPUT_DIR}
  COMMENT "osgdb_slugb.so -> osgdb_slug.so"
  VERBATIM)

install(TARGETS osgdb_slug LIBRARY DESTINATION ${OSGDB_SLUG_INSTALL_DIR} COMPONENT osgdb_slug)
install(CODE "file(CREATE_LINK osgdb_slug.so \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${OSGDB_SLUG_INSTALL_DIR}/osgdb_slugb.so\" SYMBOLIC)"
  COMPONENT osgdb_slug)
