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
//   AffineRadial:  the circles from the start circle (center (focalX, focalY), radius innerRadius;
//                  t = 0) to the end circle (the unit circle; t = 1), center and radius linear in
//                  t: t is the largest on whose circle q lies with a radius >= 0 (the canvas and
//                  SVG 2 two-circle gradient). Concentric (the focal point at the origin):
//                  t = (|q| - innerRadius) / (1 - innerRadius). Where the start circle is not
//                  inside the end one, points on no such circle are not painted.
//   Sweep:         t = angle(q) * sqrt(|det transform|) / (2 pi), angle(q) = atan2(q.y, q.x)
//                  taken in [0, 2 pi): the start direction maps to +x and the matrix's scale
//                  encodes the arc span (2 pi / span), which angles alone are blind to.
// `spread` maps t outside [0, 1] into it (spreadParameter()); the ramp is sampled there.
struct GradientInfo {
	enum class Type { Linear, Radial, AffineRadial, Sweep };

	// SVG's spreadMethod: Pad takes the end stops' colors, Reflect mirrors every other period,
	// Repeat starts each period over.
	enum class Spread { Pad, Reflect, Repeat };

	Type type = Type::Linear;
	std::vector<GradientStop> stops;
	Matrix transform;
	// The start circle's radius as a fraction of the end circle's (>= 0); 0 = a point.
	slug_t innerRadius = 0;
	// The start circle's center in gradient space (radial types only); (0, 0) = concentric.
	slug_t focalX = 0;
	slug_t focalY = 0;
	Spread spread = Spread::Pad;

	// Whether the start circle's center is off the end circle's (a two-circle radial).
	bool offCenter() const noexcept { return focalX != 0 || focalY != 0; }

	friend bool operator==(const GradientInfo&, const GradientInfo&) = default;
};

// The largest |focalX|, |focalY| and innerRadius validateGradient() accepts, in end-circle radii
// (keeps the shaders' float arithmetic far from overflow).
inline constexpr double MAX_FOCAL_REACH = 1e4;

// t in [0, 1] for the ramp: t clamped (Pad), t - 2 floor(t / 2) mirrored past 1 (Reflect), or
// t - floor(t) (Repeat); 0 for an infinite t (or NaN) that reflects or repeats.
double spreadParameter(GradientInfo::Spread spread, double t);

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
