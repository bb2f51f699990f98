#pragma once

// The fragment shader's coverage math, written with GLM so that it does what
// shaders/slug_coverage.glsl does, operation for operation. Two differences, same results: a
// curve's step across the ray (Across) is split from the step along it, so that the samples of
// a frame's row or column share it (render.cpp), and pastPixel() skips a solve the result does
// not depend on. The shader's branches are written as selects where that is cheaper there
// (slug_addRoot, slug_solveRoots): the same operations on every value that is used. Any other
// change here is a change there.

#include <cmath>

#include <glm/glm.hpp>

namespace slughorn::coverage {

using glm::uint;
using glm::vec2;
using glm::vec4;

// Up to 4 crossings of one ray are kept inside the sample's pixel (|r| < 0.5 pixel) to apply
// the fill rule there: a filtered winding number is not a covered fraction once edges overlap
// inside a pixel (two coincident edges give winding 2 over half the pixel: filtered 1, covered
// 0.5; thin even-odd rings average to fractional windings). Free slots hold position -0.5 and
// no winding change, so they sort last and add nothing.
inline constexpr uint PIXEL_CROSSINGS = 4u;

// One ray's accumulated state: the winding of the crossings beyond the pixel, the crossings
// inside it (position in pixels, winding change), and the closeness weight of the nearest.
struct Ray {
	float beyond = 0.0f;
	vec4 pos = vec4(-0.5f);
	vec4 side = vec4(0.0f);
	uint count = 0u;
	float wgt = 0.0f;
};

// Both rays' accumulated state at one sample. `keep` is false for a shape whose every region
// has winding 0 or one common +-1 (Shape::windingOverlaps false): there the filtered winding is
// the covered fraction, so each crossing just adds its filtered part to `beyond` (1.x's single
// sum, and no slots to keep or sort).
struct RayState {
	Ray x; // horizontal ray (toward +x)
	Ray y; // vertical ray (toward +y)
	uint iters = 0u;
	bool keep = true;
};

// glm::abs (x >= 0 ? x : -x) as a sign-bit clear, which the compiler keeps branch-free: the same
// value but for a NaN's sign, which no result here depends on (its every use compares it or
// carries the NaN on).
inline float absOf(float x) {
	return std::fabs(x);
}

inline float saturate(float v) {
	return glm::clamp(v, 0.0f, 1.0f);
}

// Lengyel's root eligibility code from the signs of the three y values (relative to the ray):
// bit 0 = root t1 is a crossing, bit 8 = root t2 is one. Consecutive curves sharing an endpoint
// on the ray count it exactly once.
inline uint calcRootCode(float y1, float y2, float y3) {
	const uint i1 = glm::floatBitsToUint(y1) >> 31u;
	const uint i2 = glm::floatBitsToUint(y2) >> 30u;
	const uint i3 = glm::floatBitsToUint(y3) >> 29u;

	uint shift = (i2 & 2u) | (i1 & ~2u);

	shift = (i3 & 4u) | (shift & ~4u);

	return (0x2E74u >> shift) & 0x0101u;
}

// A crossing at r pixels along the ray (from the sample) changing the winding by `side`: past
// the pixel it counts whole, inside it is kept, behind the sample's pixel it does not count.
// Once 4 are kept, the one nearest a pixel side (of those and the new one) goes to that side,
// so the result depends only on the set of crossings, not on their order. Not kept: the part
// of the pixel beyond the crossing counts.
inline void addCrossing(Ray& ray, float r, float side, bool keep) {
	if(!keep) ray.beyond += side * saturate(r + 0.5f);

	else if(r >= 0.5f) ray.beyond += side;

	else if(r > -0.5f) {
		if(ray.count < PIXEL_CROSSINGS) {
			ray.pos[int(ray.count)] = r;
			ray.side[int(ray.count)] = side;
			ray.count++;
		}

		else {
			const vec4 reach = glm::abs(ray.pos);
			const int farthest = reach.x >= glm::max(reach.y, glm::max(reach.z, reach.w)) ? 0 :
				(reach.y >= glm::max(reach.z, reach.w) ? 1 : (reach.z >= reach.w ? 2 : 3));
			float p = r;
			float w = side;

			if(reach[farthest] > glm::abs(r)) {
				p = ray.pos[farthest];
				w = ray.side[farthest];
				ray.pos[farthest] = r;
				ray.side[farthest] = side;
			}

			if(p >= 0.0f) ray.beyond += w;
		}
	}

	ray.wgt = glm::max(ray.wgt, saturate(1.0f - absOf(r) * 2.0f));
}

// The discriminant of y(t) = a t^2 - 2 b t + c, over 4.
inline float discriminant(float a, float b, float c) {
	return b * b - a * c;
}

// False when `code` claims a pair of crossings but y(t) has no real root (disc below or at 0):
// the curve bends toward the ray without reaching it, and the pair would cancel.
inline bool crossesRay(uint code, float disc) {
	return code != 0x0101u || disc > 0.0f;
}

// Roots t1 = (b - d) / a and t2 = (b + d) / a of y(t) = a t^2 - 2 b t + c for the crossings
// `code` marks eligible, in the stable form: q = b + sign(b) d has no cancellation, one root is
// q / a and the other c / q. The eligible root of a (nearly) straight curve is always c / q, so
// no threshold on a is needed. False when crossesRay() is.
inline bool solveRoots(float a, float b, float c, uint code, vec2& t) {
	const float disc = discriminant(a, b, c);

	if(!crossesRay(code, disc)) return false;

	// A single eligible crossing always exists; a disc rounded below zero is a double root.
	const float d = glm::sqrt(glm::max(disc, 0.0f));
	const float q = b >= 0.0f ? b + d : b - d;
	const float rootQ = q / a;
	const float rootC = q != 0.0f ? c / q : 0.0f;

	t = b >= 0.0f ? vec2(rootC, rootQ) : vec2(rootQ, rootC);

	return true;
}

// CPU only (the shader always solves): true when a curve lies wholly past the sample's pixel
// along the ray (its coordinates there, relative to the sample, in [minAlong, maxAlong]), by
// more than a solved crossing's rounding (under 1/1000 of maxAlong, for the roots of a near
// tangent; 1/256 is allowed). Its crossings are then past the pixel, where every position counts
// the same (addCrossing at r >= 0.5), so they need not be solved for.
inline bool pastPixel(float minAlong, float maxAlong, float ppu) {
	return (minAlong - maxAlong * (1.0f / 256.0f)) * ppu > 0.5f;
}

// One curve across one ray, relative to the sample (y1, y2, y3 for the horizontal ray): the
// root code and y(t) = a t^2 - 2 b t + c. The same for every sample on the ray's line.
struct Across {
	uint code;
	float a;
	float b;
	float c;
};

inline Across across(float p1, float p2, float p3) {
	return {calcRootCode(p1, p2, p3), p1 - p2 * 2.0f + p3, p1 - p2, p1};
}

// The largest of a curve's coordinates along a ray (relative to the sample).
inline float alongMax(float p1, float p2, float p3) {
	return glm::max(glm::max(p1, p2), p3);
}

// (min, max) of p1, p2, p3, given their max `hi` (alongMax()), or with `back` of -p1, -p2, -p3:
// found on the values as given, as glm::min of negations is the negated glm::max ((b > a) ? -b :
// -a either way, NaN included).
inline vec2 extent(float p1, float p2, float p3, float hi, bool back) {
	const float lo = glm::min(glm::min(p1, p2), p3);

	return back ? vec2(-hi, -lo) : vec2(lo, hi);
}

// The positions, in pixels along the ray, of the roots t: p1, p2, p3 are the control
// coordinates along it, relative to the sample.
inline vec2 alongRay(vec2 t, float p1, float p2, float p3, float ppu) {
	const float a = p1 - p2 * 2.0f + p3;
	const float b = p1 - p2;

	return vec2((a * t.x - b * 2.0f) * t.x + p1, (a * t.y - b * 2.0f) * t.y + p1) * ppu;
}

// Adds one curve's crossings to a ray: q across it, p1, p2, p3 along it; the crossing at root t1
// changes the winding by `side`, at t2 by -side. `roots(t)` is solveRoots() on q, or the roots a
// row of samples solved once; a curve past the pixel needs none. `extent`: (min, max) of p1, p2, p3.
template <class Roots>
inline void addCurve(Ray& ray, const Across& q, float p1, float p2, float p3, vec2 extent, float ppu, float side, bool keep, Roots roots) {
	if(q.code == 0u) return;

	// Its crossings at r along the ray, as `code` marks them.
	const auto add = [&](vec2 r) {
		if((q.code & 1u) != 0u) addCrossing(ray, r.x, side, keep);
		if(q.code > 1u) addCrossing(ray, r.y, -side, keep);
	};

	// Past the pixel: at a constant r, which the compiler folds into addCrossing.
	if(pastPixel(extent.x, extent.y, ppu)) {
		if(crossesRay(q.code, discriminant(q.a, q.b, q.c))) add(vec2(1.0f));

		return;
	}

	vec2 t;

	if(roots(t)) add(alongRay(t, p1, p2, p3, ppu));
}

// Adds one curve to the horizontal ray (toward +x, or with `back` toward -x): q across it, x1,
// x2, x3 along it (relative to the sample), hi their alongMax() (a banded walk has it from its
// stop test), roots as for addCurve(). The ray toward -x is the one
// toward +x of the mirrored outline: positions and winding changes negate (exactly; the shader
// negates the solved positions, which gives the same bits).
template <class Roots>
inline void addHorizontal(RayState& s, const Across& q, float x1, float x2, float x3, float hi, float ppu, bool back, Roots roots) {
	const vec2 e = extent(x1, x2, x3, hi, back);

	if(back) addCurve(s.x, q, -x1, -x2, -x3, e, ppu, -1.0f, s.keep, roots);

	else addCurve(s.x, q, x1, x2, x3, e, ppu, 1.0f, s.keep, roots);
}

// Adds one curve to the horizontal ray of a sample at the origin: p12 = (p1, p2), p3, all
// relative to the sample, in local units; ppu = pixels per local unit along x.
inline void addHorizontal(RayState& s, vec4 p12, vec2 p3, float hi, float ppu, bool back) {
	const Across q = across(p12.y, p12.w, p3.y);

	addHorizontal(s, q, p12.x, p12.z, p3.x, hi, ppu, back, [&](vec2& t) { return solveRoots(q.a, q.b, q.c, q.code, t); });
}

// The vertical ray (toward +y, or -y): the same with the axes swapped and the opposite sign, so
// both rays agree on the winding's sign.
template <class Roots>
inline void addVertical(RayState& s, const Across& q, float y1, float y2, float y3, float hi, float ppu, bool back, Roots roots) {
	const vec2 e = extent(y1, y2, y3, hi, back);

	if(back) addCurve(s.y, q, -y1, -y2, -y3, e, ppu, 1.0f, s.keep, roots);

	else addCurve(s.y, q, y1, y2, y3, e, ppu, -1.0f, s.keep, roots);
}

inline void addVertical(RayState& s, vec4 p12, vec2 p3, float hi, float ppu, bool back) {
	const Across q = across(p12.x, p12.z, p3.x);

	addVertical(s, q, p12.y, p12.w, p3.y, hi, ppu, back, [&](vec2& t) { return solveRoots(q.a, q.b, q.c, q.code, t); });
}

// True when a curve (relative to the sample) lies entirely more than half a pixel behind the
// ray along `along`: with lists sorted by descending maximum, every later curve does too.
inline bool behindRay(float maxAlong, float ppu) {
	return maxAlong * ppu < -0.5f;
}

// The same for a ray cast backwards, walking the list from its end (RayWalk): true when the
// curve's maximum less `span` (the longest curve extent along the axis) lies more than half a
// pixel ahead of the sample, so that it and every curve before it in the list start ahead of
// the pixel.
inline bool aheadOfRay(float maxAlong, float span, float ppu) {
	return (maxAlong - span) * ppu > 0.5f;
}

// Whether a winding number (a whole number) is inside under the fill rule: 1 or 0; a filtered
// winding in [-1, 1] (crossings not kept) is its own coverage under both rules.
inline float filled(float winding, bool evenOdd) {
	return evenOdd ? glm::mod(absOf(winding), 2.0f) : glm::min(absOf(winding), 1.0f);
}

// Orders two kept crossings by descending position.
inline void order(float& pa, float& sa, float& pb, float& sb) {
	if(pa < pb) {
		const float p = pa;
		const float w = sa;

		pa = pb;
		sa = sb;
		pb = p;
		sb = w;
	}
}

// The covered fraction of the pixel's span along the ray under the fill rule: the crossings
// inside it sorted from the far side, the winding walked back from the far side's.
inline float rayCoverage(Ray ray, bool evenOdd) {
	if(ray.count == 0u) return filled(ray.beyond, evenOdd);

	if(ray.count == 1u) return (0.5f - ray.pos.x) * filled(ray.beyond, evenOdd) + (ray.pos.x + 0.5f) * filled(ray.beyond + ray.side.x, evenOdd);

	// A sorting network of the 4 slots (5 comparators).
	order(ray.pos.x, ray.side.x, ray.pos.y, ray.side.y);
	order(ray.pos.z, ray.side.z, ray.pos.w, ray.side.w);
	order(ray.pos.x, ray.side.x, ray.pos.z, ray.side.z);
	order(ray.pos.y, ray.side.y, ray.pos.w, ray.side.w);
	order(ray.pos.y, ray.side.y, ray.pos.z, ray.side.z);

	float winding = ray.beyond;
	float edge = 0.5f;
	float coverage = 0.0f;

	for(int i = 0; i < 4; i++) {
		coverage += (edge - ray.pos[i]) * filled(winding, evenOdd);
		winding += ray.side[i];
		edge = ray.pos[i];
	}

	return coverage + (edge + 0.5f) * filled(winding, evenOdd);
}

// Combines both rays' coverage: the weighted mean where either ray is near an edge, and the
// smaller where neither is (interior and exterior).
inline float combine(float xcov, float ycov, const RayState& s) {
	return saturate(glm::max((xcov * s.x.wgt + ycov * s.y.wgt) / glm::max(s.x.wgt + s.y.wgt, 1.0f / 65536.0f), glm::min(xcov, ycov)));
}

} // namespace slughorn::coverage
