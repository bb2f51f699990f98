#pragma once

// The exact-area mode's math (render::Quality::Exact), operation for operation what
// shaders/slug_exact_area.glsl does; any change here is a change there.
//
// A pixel's coverage is the area of the outline inside its square. In pixel units around the
// sample the square is [-0.5, 0.5]^2, and the integral of the winding number over it is, by the
// horizontal rays' count of crossings, the sum over the curves of
//     integral of (clamp(x, -0.5, 0.5) + 0.5) d clamp(y, ya, yb)
// along each: the covered part of each row, from the pixel's left side. Split by the rows
// [ya, yb] of each horizontal band the pixel overlaps, every curve piece counts once. Cut where a
// curve enters and leaves the pixel's rows and columns, each part is closed form: nothing left of
// the pixel, its height change right of it, and the area under a quadratic inside it.

#include <cmath>

#include <glm/glm.hpp>

namespace slughorn::exact_area {

using glm::vec2;

// The quadratic p1, p2, p3 at the blossom (s, t): its point at s = t, else the control point of
// its piece from s to t (which lies in that piece's box when the piece is monotone on both axes,
// so the piece's area comes from numbers of its own size).
inline vec2 blossom(vec2 p1, vec2 p2, vec2 p3, float s, float t) {
	return p1 + (p2 - p1) * (s + t) + (p1 - p2 * 2.0f + p3) * (s * t);
}

// The parameter in [lo, hi] where the coordinate q(t) = a t^2 - 2 b t + c of a piece monotone on
// [lo, hi], rising (sign 1) or falling (-1), equals v: the root of that direction, in whichever
// of its two forms has no cancellation (a = 0 needs no special case); clamped, a NaN to lo.
inline float monotoneRoot(float a, float b, float c, float v, float sign, float lo, float hi) {
	const float c0 = c - v;
	const float s = sign * std::sqrt(glm::max(b * b - a * c0, 0.0f));
	const float t = b * sign < 0.0f ? c0 / (b - s) : (b + s) / a;

	return t >= lo ? glm::min(t, hi) : lo;
}

// The integral of (x + 0.5) dy along the quadratic q0, q1, q2.
inline float underQuadratic(vec2 q0, vec2 q1, vec2 q2) {
	const float d1 = q1.y - q0.y;
	const float d2 = q2.y - q1.y;

	return (d1 * (q0.x * 3.0f + q1.x * 2.0f + q2.x) + d2 * (q0.x + q1.x * 2.0f + q2.x * 3.0f)) * (1.0f / 6.0f) + (d1 + d2) * 0.5f;
}

// The sum's term for the piece [t0, t1] of the curve p1, p2, p3 (pixel units from the sample), on
// which it is monotone in x and in y, over the rows [ya, yb].
inline float pieceArea(vec2 p1, vec2 p2, vec2 p3, float t0, float t1, float ya, float yb) {
	vec2 e = blossom(p1, p2, p3, t0, t0);
	vec2 f = blossom(p1, p2, p3, t1, t1);

	if(t1 <= t0 || glm::max(e.y, f.y) <= ya || glm::min(e.y, f.y) >= yb) return 0.0f;

	const vec2 a = p1 - p2 * 2.0f + p3;
	const vec2 b = p1 - p2;
	// Where it enters and leaves the rows (a rising piece at ya and yb).
	const float ySign = f.y > e.y ? 1.0f : -1.0f;
	const float yIn = ySign > 0.0f ? ya : yb;
	const float yOut = ySign > 0.0f ? yb : ya;
	float tE = t0;
	float tX = t1;

	if((e.y - yIn) * ySign < 0.0f) {
		tE = monotoneRoot(a.y, b.y, p1.y, yIn, ySign, t0, t1);
		e = vec2(blossom(p1, p2, p3, tE, tE).x, yIn);
	}

	if((f.y - yOut) * ySign > 0.0f) {
		tX = monotoneRoot(a.y, b.y, p1.y, yOut, ySign, tE, t1);
		f = vec2(blossom(p1, p2, p3, tX, tX).x, yOut);
	}

	if(glm::min(e.x, f.x) >= 0.5f) return f.y - e.y;

	if(glm::max(e.x, f.x) <= -0.5f) return 0.0f;

	// Where it enters and leaves the columns: [tA, tB] from g to h is inside the pixel.
	const float xSign = f.x >= e.x ? 1.0f : -1.0f;
	const float xIn = xSign * -0.5f;
	float tA = tE;
	float tB = tX;
	vec2 g = e;
	vec2 h = f;

	if((e.x - xIn) * xSign < 0.0f) {
		tA = monotoneRoot(a.x, b.x, p1.x, xIn, xSign, tE, tX);
		g = vec2(xIn, blossom(p1, p2, p3, tA, tA).y);
	}

	if((f.x + xIn) * xSign > 0.0f) {
		tB = monotoneRoot(a.x, b.x, p1.x, -xIn, xSign, tA, tX);
		h = vec2(-xIn, blossom(p1, p2, p3, tB, tB).y);
	}

	// The part right of the pixel covers its whole row: after h when x rises, before g when it falls.
	const float right = xSign > 0.0f ? f.y - h.y : g.y - e.y;

	return right + underQuadratic(g, blossom(p1, p2, p3, tA, tB), h);
}

// The parameter of a quadratic's extremum on one axis (coefficients a and b of pieceArea), or 1
// when it has none inside (0, 1).
inline float extremum(float a, float b) {
	const float t = a != 0.0f ? b / a : 1.0f;

	return t > 0.0f && t < 1.0f ? t : 1.0f;
}

// The sum's term for the curve p1, p2, p3 (pixel units from the sample) over the rows [ya, yb]:
// nothing for a curve outside the rows or left of the pixel, its clamped height change for one
// right of it, else its pieces between its extrema.
inline float curveArea(vec2 p1, vec2 p2, vec2 p3, float ya, float yb) {
	if(glm::max(glm::max(p1.y, p2.y), p3.y) <= ya || glm::min(glm::min(p1.y, p2.y), p3.y) >= yb) return 0.0f;

	if(glm::min(glm::min(p1.x, p2.x), p3.x) >= 0.5f) return glm::clamp(p3.y, ya, yb) - glm::clamp(p1.y, ya, yb);

	if(glm::max(glm::max(p1.x, p2.x), p3.x) <= -0.5f) return 0.0f;

	const vec2 a = p1 - p2 * 2.0f + p3;
	const vec2 b = p1 - p2;
	const float sx = extremum(a.x, b.x);
	const float sy = extremum(a.y, b.y);
	const float s1 = glm::min(sx, sy);
	const float s2 = glm::max(sx, sy);

	return pieceArea(p1, p2, p3, 0.0f, s1, ya, yb) + pieceArea(p1, p2, p3, s1, s2, ya, yb) + pieceArea(p1, p2, p3, s2, 1.0f, ya, yb);
}

} // namespace slughorn::exact_area
