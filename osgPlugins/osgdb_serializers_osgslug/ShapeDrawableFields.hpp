#pragma once

// The fields of every shape drawable's wrapper, in the order written: its atlas, layers and draw
// path; then what `extra` adds (a subdivided drawable's mesh); then whether it was compiled, which
// compiles it once, after everything it is made from has been read.

#include <functional>

#include <osgDB/ObjectWrapper>

namespace osgSlug::serializers {

void addShapeDrawableFields(osgDB::ObjectWrapper* wrapper, const std::function<void(osgDB::ObjectWrapper*)>& extra = {});

} // namespace osgSlug::serializers
