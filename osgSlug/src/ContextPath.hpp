#pragma once

// Which drawable path a graphics context runs: the one predicate that both the drawables and the
// program selector (ShaderLibrary's SSBO program) ask, so that the data and the program agree.

#include <osg/State>

#include "osgSlug/ShapeDrawable.hpp"

namespace osgSlug {

// True when the context of `state` runs the SSBO path: GL 4.3 and GLSL 4.30.
bool hasStorageBuffers(const osg::State& state);

// The path a drawable that asks for `preferred` draws through on the context of `state`. The
// first SSBO drawable that falls back to GL3 on a context says so once (osg::notify, NOTICE),
// naming the context's GL and GLSL versions.
ShapeDrawable::DrawPath drawPathOn(const osg::State& state, ShapeDrawable::DrawPath preferred);

} // namespace osgSlug
