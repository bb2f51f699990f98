#pragma once

// The GLSL programs of both drawable paths, assembled from shaders/ (embedded at build time;
// OSGSLUG_SHADER_PATH names a directory whose files override the embedded ones).

#include <string>

#include <osg/Program>

#include "osgSlug/ShapeDrawable.hpp"

namespace osgSlug::shaders {

// The text of one shader file; throws std::runtime_error naming the file when it is missing.
std::string source(const std::string& name);

// The program of the drawables that ask for `path`, shared by all of them (built once per
// process). The SSBO program applies the GL3 program instead on contexts without storage
// buffers, where drawPathOn() sends the drawables' data through the GL3 path.
osg::Program* program(ShapeDrawable::DrawPath path);

// Forgets both programs' objects in the context of `state`, which is closing: a later context
// that reuses its context id must link them anew, not use handles of a destroyed context.
void releaseGLObjects(osg::State* state);

} // namespace osgSlug::shaders
