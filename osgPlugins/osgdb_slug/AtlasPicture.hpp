#pragma once

// readImage of an atlas file: what readNode shows (SceneLayout), drawn by slughorn's CPU
// renderer, the renderer the GPU output is tested against.

#include <osg/Image>
#include <slughorn/atlas.hpp>

#include "PluginOptions.hpp"

namespace osgSlugPlugin {

// Most pixels along either side of a picture.
inline constexpr uint32_t MAX_PICTURE_SIDE = 16384;

// The scene of `options` laid out in ems (size= does not apply) at options.pixelsPerEm, framed by
// its layers' bounding box and one pixel of margin: RGBA8, straight alpha, over transparent black
// or opaque over background=. Throws std::invalid_argument (naming ppem=) for a picture larger
// than MAX_PICTURE_SIDE either way, and as layoutScene() does.
osg::ref_ptr<osg::Image> atlasPicture(const slughorn::Atlas& atlas, const PluginOptions& options);

} // namespace osgSlugPlugin
