#include "AtlasPicture.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include <slughorn/composite_render.hpp>
#include <slughorn/grid_frame.hpp>

#include "SceneLayout.hpp"

namespace osgSlugPlugin {

namespace {

unsigned char byteOf(double value) {
	return static_cast<unsigned char>(std::lround(std::clamp(value, 0.0, 1.0) * 255.0));
}

} // namespace

osg::ref_ptr<osg::Image> atlasPicture(const slughorn::Atlas& atlas, const PluginOptions& options) {
	PluginOptions inEms = options;

	inEms.size = 1.0;

	slughorn::CompositeShape all;

	for(const PlacedComposite& placed : layoutScene(atlas, inEms)) all.layers.insert(all.layers.end(), placed.composite.layers.begin(), placed.composite.layers.end());

	const std::optional<slughorn::Quad> box = all.boundingBox(atlas);

	if(!box) throw std::invalid_argument("nothing to draw");

	const double ppem = options.pixelsPerEm;
	const double width = std::ceil(double(box->width()) * ppem) + 2.0;
	const double height = std::ceil(double(box->height()) * ppem) + 2.0;

	if(width > MAX_PICTURE_SIDE || height > MAX_PICTURE_SIDE)
	{
		std::ostringstream message;

		message << "option ppem=" << ppem << " makes a picture of " << width << " x " << height << " pixels, more than " << MAX_PICTURE_SIDE << " on a side";

		throw std::invalid_argument(message.str());
	}

	const slughorn::GridFrame frame{double(box->x0) - 1.0 / ppem, double(box->y1) + 1.0 / ppem, ppem, uint32_t(width), uint32_t(height)};
	const slughorn::render::ColorGrid grid =
		slughorn::render::renderComposite(atlas, all, frame, options.exact ? slughorn::render::Quality::Exact : slughorn::render::Quality::Rays);
	osg::ref_ptr<osg::Image> image = new osg::Image;

	image->allocateImage(int(frame.width), int(frame.height), 1, GL_RGBA, GL_UNSIGNED_BYTE);

	for(uint32_t row = 0; row < frame.height; row++) {
		// osg::Image rows go up from the bottom.
		unsigned char* out = image->data(0, frame.height - 1 - row);

		for(uint32_t col = 0; col < frame.width; col++, out += 4) {
			slughorn::Color c = grid.at(row, col);

			if(options.background) {
				const slughorn::Color& b = *options.background;
				const float under = 1.0f - c.a;

				c = {c.r + b.r * b.a * under, c.g + b.g * b.a * under, c.b + b.b * b.a * under, c.a + b.a * under};
			}

			const double a = double(c.a);

			out[0] = byteOf(a > 0 ? double(c.r) / a : 0.0);
			out[1] = byteOf(a > 0 ? double(c.g) / a : 0.0);
			out[2] = byteOf(a > 0 ? double(c.b) / a : 0.0);
			out[3] = byteOf(a);
		}
	}

	return image;
}

} // namespace osgSlugPlugin
