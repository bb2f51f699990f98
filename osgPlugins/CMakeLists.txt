# osgDB plugins (loaded by osgDB through OSG_LIBRARY_PATH; see README "The osgDB plugin").
add_subdirectory(osgdb_slug)
