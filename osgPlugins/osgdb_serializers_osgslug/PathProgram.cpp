// The program osgSlug's drawables compile with (osgSlug::PathProgram, private to the library) in
// scene files: its name only, never its shaders. It is read as an empty osg::Program that holds
// the drawable's StateSet slot until the drawable compiles, which puts the library's program
// there, so that a scene saved now draws with the shaders of the library that reads it.

#include <osg/Program>
#include <osgDB/ObjectWrapper>

REGISTER_OBJECT_WRAPPER2(osgSlug_PathProgram, new osg::Program, osg::Program, "osgSlug::PathProgram", "osg::Object osg::StateAttribute osgSlug::PathProgram") {
	(void)wrapper;
}
