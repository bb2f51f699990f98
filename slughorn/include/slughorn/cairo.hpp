#pragma once

// The Cairo backend: the current path of a cairo_t into an Atlas shape.
//
// Declarations only; the implementation is in slughorn/impl/cairo.hpp. Either link the slughorn
// library built with SLUGHORN_CAIRO (it compiles src/backends/cairo.cpp), or, in exactly one of
// your own .cpp files,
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
// decomposePath() does.
Transform loadShape(cairo_t* cr, Atlas& atlas, const Key& key, slug_t scale = 1, bool autoMetrics = true,
	Origin origin = {});

} // namespace slughorn::cairo

#ifdef SLUGHORN_CAIRO_IMPLEMENTATION
#include "impl/cairo.hpp"
#endif
