#pragma once

// The GLSL programs of both drawable paths, assembled from shaders/ (embedded at build time;
// OSGSLUG_SHADER_PATH names a directory whose files override the embedded ones).

#include <string>

#include <osg/Program>

namespace osgSlug::shaders {

enum class Path { SSBO, GL3 };

// The text of one shader file; throws std::runtime_error naming the file when it is missing.
std::string source(const std::string& name);

// The program of a path, shared by every drawable of that path (built once per process).
osg::Program* program(Path path);

// Forgets both programs' objects in the context of `state`, which is closing: a later context
// that reuses its context id must link them anew, not use handles of a destroyed context.
void releaseGLObjects(osg::State* state);

} // namespace osgSlug::shaders
