#pragma once

// The fragment shader's coverage math, written with GLM so that it reads line for line like
// shaders/slug_coverage.glsl. Any change here is a change there.

#include <glm/glm.hpp>

namespace slughorn::coverage {

using glm::uint;
using glm::vec2;
using glm::vec4;

// Both rays' accumulated state at one sample.
struct RayState {
	float xcov = 0.0f;
	float ycov = 0.0f;
	float xwgt = 0.0f;
	float ywgt = 0.0f;
	uint iters = 0u;
};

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

// Roots t1 = (b - d) / a and t2 = (b + d) / a of y(t) = a t^2 - 2 b t + c for the crossings
// `code` marks eligible, in the stable form: q = b + sign(b) d has no cancellation, one root is
// q / a and the other c / q. The eligible root of a (nearly) straight curve is always c / q, so
// no threshold on a is needed. False when the code claims a pair of crossings but there is no
// real root: the curve bends toward the ray without reaching it, and the pair would cancel.
inline bool solveRoots(float a, float b, float c, uint code, vec2& t) {
	const float disc = b * b - a * c;

	if(code == 0x0101u && !(disc > 0.0f)) return false;

	// A single eligible crossing always exists; a disc rounded below zero is a double root.
	const float d = glm::sqrt(glm::max(disc, 0.0f));
	const float q = b >= 0.0f ? b + d : b - d;
	const float rootQ = q / a;
	const float rootC = q != 0.0f ? c / q : 0.0f;

	t = b >= 0.0f ? vec2(rootC, rootQ) : vec2(rootQ, rootC);

	return true;
}

// Adds one curve to the horizontal ray (toward +x) of a sample at the origin: p12 = (p1, p2),
// p3, all relative to the sample, in local units; ppu = pixels per local unit along x.
inline void addHorizontal(RayState& s, vec4 p12, vec2 p3, float ppu) {
	const uint code = calcRootCode(p12.y, p12.w, p3.y);

	if(code == 0u) return;

	const float ay = p12.y - p12.w * 2.0f + p3.y;
	const float by = p12.y - p12.w;
	vec2 t;

	if(!solveRoots(ay, by, p12.y, code, t)) return;

	const float ax = p12.x - p12.z * 2.0f + p3.x;
	const float bx = p12.x - p12.z;
	const vec2 r = vec2((ax * t.x - bx * 2.0f) * t.x + p12.x, (ax * t.y - bx * 2.0f) * t.y + p12.x) * ppu;

	if((code & 1u) != 0u) {
		s.xcov += saturate(r.x + 0.5f);
		s.xwgt = glm::max(s.xwgt, saturate(1.0f - glm::abs(r.x) * 2.0f));
	}

	if(code > 1u) {
		s.xcov -= saturate(r.y + 0.5f);
		s.xwgt = glm::max(s.xwgt, saturate(1.0f - glm::abs(r.y) * 2.0f));
	}
}

// The vertical ray (toward +y): the same with the axes swapped and the opposite sign, so both
// rays agree on the winding's sign.
inline void addVertical(RayState& s, vec4 p12, vec2 p3, float ppu) {
	const uint code = calcRootCode(p12.x, p12.z, p3.x);

	if(code == 0u) return;

	const float ax = p12.x - p12.z * 2.0f + p3.x;
	const float bx = p12.x - p12.z;
	vec2 t;

	if(!solveRoots(ax, bx, p12.x, code, t)) return;

	const float ay = p12.y - p12.w * 2.0f + p3.y;
	const float by = p12.y - p12.w;
	const vec2 r = vec2((ay * t.x - by * 2.0f) * t.x + p12.y, (ay * t.y - by * 2.0f) * t.y + p12.y) * ppu;

	if((code & 1u) != 0u) {
		s.ycov -= saturate(r.x + 0.5f);
		s.ywgt = glm::max(s.ywgt, saturate(1.0f - glm::abs(r.x) * 2.0f));
	}

	if(code > 1u) {
		s.ycov += saturate(r.y + 0.5f);
		s.ywgt = glm::max(s.ywgt, saturate(1.0f - glm::abs(r.y) * 2.0f));
	}
}

// True when a curve (relative to the sample) lies entirely more than half a pixel behind the
// ray along `along`: with lists sorted by descending maximum, every later curve does too.
inline bool behindRay(float maxAlong, float ppu) {
	return maxAlong * ppu < -0.5f;
}

// Combines both rays: the weighted mean where either ray is near an edge, and the smaller
// winding where neither is (interior and exterior), then the fill rule.
inline float combine(const RayState& s, bool evenOdd) {
	float coverage = glm::max(
		glm::abs(s.xcov * s.xwgt + s.ycov * s.ywgt) / glm::max(s.xwgt + s.ywgt, 1.0f / 65536.0f),
		glm::min(glm::abs(s.xcov), glm::abs(s.ycov)));

	if(evenOdd) coverage = 1.0f - glm::abs(1.0f - glm::fract(coverage * 0.5f) * 2.0f);

	return saturate(coverage);
}

} // namespace slughorn::coverage
