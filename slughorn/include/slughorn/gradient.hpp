#pragma once

#include <string>
#include <vector>

#include "color.hpp"
#include "matrix.hpp"
#include "scalar.hpp"

namespace slughorn {

// One color stop; t in [0, 1].
struct GradientStop {
	slug_t t = 0;
	Color color;

	friend bool operator==(const GradientStop&, const GradientStop&) = default;
};

// A gradient in a shape's em space. `transform` maps an em-space point p to gradient space,
// q = transform * p, where each type takes its parameter t:
//   Linear:        t = q.x                                  (p0 -> 0, p1 -> 1)
//   Radial,
//   AffineRadial:  t = (|q| - innerRadius) / (1 - innerRadius)  (outer circle = unit circle)
//   Sweep:         t = angle(q) * sqrt(|det transform|) / (2 pi), angle(q) = atan2(q.y, q.x)
//                  taken in [0, 2 pi): the start direction maps to +x and the matrix's scale
//                  encodes the arc span (2 pi / span), which angles alone are blind to.
// Colors outside [0, 1] are clamped to the end stops (pad spread).
struct GradientInfo {
	enum class Type { Linear, Radial, AffineRadial, Sweep };

	Type type = Type::Linear;
	std::vector<GradientStop> stops;
	Matrix transform;
	// Inner radius as a fraction of the outer one, in [0, 1); 0 = solid center.
	slug_t innerRadius = 0;

	friend bool operator==(const GradientInfo&, const GradientInfo&) = default;
};

// Linear gradient from (x0, y0) (t = 0) to (x1, y1) (t = 1); throws std::invalid_argument when
// the two points coincide or are not finite.
Matrix buildLinearGradientMatrix(slug_t x0, slug_t y0, slug_t x1, slug_t y1);

// Circular gradient centered at (cx, cy) with outer radius r; throws std::invalid_argument
// unless r > 0 and all values are finite.
Matrix buildRadialGradientMatrix(slug_t cx, slug_t cy, slug_t r);

// Sweep around (cx, cy) starting at startAngle (radians from +x, counter-clockwise) and covering
// arcSpan radians (2 pi for a full turn); throws std::invalid_argument unless 0 < |arcSpan| <= 2 pi.
Matrix buildSweepGradientMatrix(slug_t cx, slug_t cy, slug_t startAngle, slug_t arcSpan);

// Checks a gradient for use; returns an empty string when valid, else what is wrong.
std::string validateGradient(const GradientInfo& gradient);

} // namespace slughorn
