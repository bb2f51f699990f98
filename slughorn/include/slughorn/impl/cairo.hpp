#pragma once

// The implementation of slughorn/cairo.hpp: compiled into the library, or into one translation
// unit of a program that defines SLUGHORN_CAIRO_IMPLEMENTATION before including slughorn/cairo.hpp.

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include "../detail/contour_builder.hpp"
#include "../curve.hpp"

namespace slughorn::cairo {

namespace {

// cairo_copy_path()'s result, destroyed with it.
using PathCopy = std::unique_ptr<cairo_path_t, decltype(&cairo_path_destroy)>;

} // namespace

std::pair<Atlas::ShapeInfo, Transform> decomposePath(cairo_t* cr, slug_t scale, bool autoMetrics, Origin origin) {
	if(!cr) throw std::invalid_argument("slughorn::cairo::decomposePath: null cairo_t");

	if(!std::isfinite(scale) || !(scale > 0))
		throw std::invalid_argument("slughorn::cairo::decomposePath: scale " + std::to_string(scale) +
			" must be positive and finite");

	const PathCopy path(cairo_copy_path(cr), &cairo_path_destroy);

	if(path->status != CAIRO_STATUS_SUCCESS)
		throw std::runtime_error(std::string("slughorn::cairo::decomposePath: cannot read the path: ") +
			cairo_status_to_string(path->status));

	const double s = scale;
	ContourBuilder contours;

	for(int i = 0; i < path->num_data; i += path->data[i].header.length) {
		const cairo_path_data_t* d = &path->data[i];

		switch(d->header.type) {
		case CAIRO_PATH_MOVE_TO: contours.moveTo(d[1].point.x * s, d[1].point.y * s); break;
		case CAIRO_PATH_LINE_TO: contours.lineTo(d[1].point.x * s, d[1].point.y * s); break;
		case CAIRO_PATH_CURVE_TO:
			contours.cubicTo(d[1].point.x * s, d[1].point.y * s, d[2].point.x * s, d[2].point.y * s,
				d[3].point.x * s, d[3].point.y * s);
			break;
		case CAIRO_PATH_CLOSE_PATH: contours.close(); break;
		}
	}

	Atlas::ShapeInfo info;

	info.curves = contours.finish();
	info.autoMetrics = autoMetrics;
	info.origin = origin.type == Origin::Type::Explicit ? Origin(cv(origin.x * s), cv(origin.y * s)) : origin;
	info.fillRule = cairo_get_fill_rule(cr) == CAIRO_FILL_RULE_EVEN_ODD ? FillRule::EvenOdd : FillRule::NonZero;

	const Transform transform = autoMetrics ? info.origin.resolve(exactExtent(info.curves)) : Transform{};

	return {std::move(info), transform};
}

Transform loadShape(cairo_t* cr, Atlas& atlas, const Key& key, slug_t scale, bool autoMetrics, Origin origin) {
	auto [info, transform] = decomposePath(cr, scale, autoMetrics, origin);

	if(const auto added = atlas.addShape(key, std::move(info))) return *added;

	const Shape* existing = atlas.getShape(key);

	return {existing->originX, existing->originY};
}

} // namespace slughorn::cairo
