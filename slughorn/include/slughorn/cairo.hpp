#pragma once

// The Cairo backend: the current path of a cairo_t into an Atlas shape.
//
// Header-only with a gated implementation. Either link the slughorn library built with
// SLUGHORN_CAIRO (it compiles src/cairo.cpp), or, in exactly one of your own .cpp files,
//   #define SLUGHORN_CAIRO_IMPLEMENTATION
//   #include <slughorn/cairo.hpp>
// (before any other inclusion of this header in that file), never both.
//
// The path is read with cairo_copy_path(), so in user space under the CTM current at the call
// (Cairo keeps paths in device space): to mirror Cairo's y-down canvas into slughorn's y-up
// em-space, call cairo_scale(cr, 1, -1) just before decomposing. Each coordinate is multiplied by
// `scale` in double and rounded once. Lines become straight quadratics, Cairo's cubics
// (CAIRO_PATH_CURVE_TO, also what cairo_arc() emits) go through the shared bounded-error
// converter (appendCubicAsQuadratics, DEFAULT_CUBIC_TOLERANCE em after scaling), and every
// subpath is closed, as cairo_fill() closes it. The fill rule is the context's
// (cairo_get_fill_rule). The path itself is left untouched.

#include <utility>

#include <cairo.h>

#include "atlas.hpp"
#include "key.hpp"
#include "scalar.hpp"
#include "shape.hpp"
#include "transform.hpp"

namespace slughorn::cairo {

// The current path of `cr` as a ShapeInfo, and the local-origin Transform that
// Atlas::addShape(key, info) will subtract and return: `origin` of the curves' extent when
// autoMetrics is true (see the local-origin convention), zero otherwise. info.curves are the
// scaled path as authored; info.autoMetrics, info.origin and info.fillRule are set (an explicit
// origin is given in Cairo user units, like the path, and scaled with it). Throws
// std::invalid_argument for a null context or a scale that is not positive and finite, and
// std::runtime_error with Cairo's status text when the context is in an error state.
std::pair<Atlas::ShapeInfo, Transform> decomposePath(
	cairo_t* cr, slug_t scale = 1, bool autoMetrics = true, Origin origin = {});

// decomposePath() registered in `atlas` under `key`. Returns the local-origin Transform of the
// shape stored under `key` (copy it into layer.transform); when `key` was already present, the
// existing shape is kept (Atlas::addShape logs it) and its Transform is returned. Throws as
// decomposePath() does, and std::logic_error when the atlas is built.
Transform loadShape(cairo_t* cr, Atlas& atlas, const Key& key, slug_t scale = 1, bool autoMetrics = true,
	Origin origin = {});

} // namespace slughorn::cairo

#ifdef SLUGHORN_CAIRO_IMPLEMENTATION

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include "contour_builder.hpp"
#include "curve.hpp"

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

#endif // SLUGHORN_CAIRO_IMPLEMENTATION
