// The exact-area quality mode (osgSlug::setQualityMode(stateSet, QualityMode::EXACT)): each
// pixel's coverage is the area of the outline inside its square, a box filter, in closed form.
// Line for line the math of slughorn/src/render/exact_area_math.hpp (which says how it works)
// and render.cpp's Sampler::renderLocalExact; any change here is a change there.
#ifdef OSGSLUG_EXACT

// The quadratic p1, p2, p3 at the blossom (s, t): its point at s = t, else the control point of
// its piece from s to t.
vec2 slug_blossom(vec2 p1, vec2 p2, vec2 p3, float s, float t) {
	return p1 + (p2 - p1) * (s + t) + (p1 - p2 * 2.0 + p3) * (s * t);
}

// The parameter in [lo, hi] where q(t) = a t^2 - 2 b t + c, monotone there in direction `sign`,
// equals v (the root of that direction in its cancellation-free form; a NaN gives lo).
float slug_monotoneRoot(float a, float b, float c, float v, float sign, float lo, float hi) {
	float c0 = c - v;
	float s = sign * sqrt(max(b * b - a * c0, 0.0));
	float t = b * sign < 0.0 ? c0 / (b - s) : (b + s) / a;

	return t >= lo ? min(t, hi) : lo;
}

// The integral of (x + 0.5) dy along the quadratic q0, q1, q2.
float slug_underQuadratic(vec2 q0, vec2 q1, vec2 q2) {
	float d1 = q1.y - q0.y;
	float d2 = q2.y - q1.y;

	return (d1 * (q0.x * 3.0 + q1.x * 2.0 + q2.x) + d2 * (q0.x + q1.x * 2.0 + q2.x * 3.0)) * (1.0 / 6.0) + (d1 + d2) * 0.5;
}

// The term of the piece [t0, t1] (monotone in x and y) over the rows [ya, yb].
float slug_pieceArea(vec2 p1, vec2 p2, vec2 p3, float t0, float t1, float ya, float yb) {
	vec2 e = slug_blossom(p1, p2, p3, t0, t0);
	vec2 f = slug_blossom(p1, p2, p3, t1, t1);

	if(t1 <= t0 || max(e.y, f.y) <= ya || min(e.y, f.y) >= yb) return 0.0;

	vec2 a = p1 - p2 * 2.0 + p3;
	vec2 b = p1 - p2;
	float ySign = f.y > e.y ? 1.0 : -1.0;
	float yIn = ySign > 0.0 ? ya : yb;
	float yOut = ySign > 0.0 ? yb : ya;
	float tE = t0;
	float tX = t1;

	if((e.y - yIn) * ySign < 0.0) {
		tE = slug_monotoneRoot(a.y, b.y, p1.y, yIn, ySign, t0, t1);
		e = vec2(slug_blossom(p1, p2, p3, tE, tE).x, yIn);
	}

	if((f.y - yOut) * ySign > 0.0) {
		tX = slug_monotoneRoot(a.y, b.y, p1.y, yOut, ySign, tE, t1);
		f = vec2(slug_blossom(p1, p2, p3, tX, tX).x, yOut);
	}

	if(min(e.x, f.x) >= 0.5) return f.y - e.y;

	if(max(e.x, f.x) <= -0.5) return 0.0;

	float xSign = f.x >= e.x ? 1.0 : -1.0;
	float xIn = xSign * -0.5;
	float tA = tE;
	float tB = tX;
	vec2 g = e;
	vec2 h = f;

	if((e.x - xIn) * xSign < 0.0) {
		tA = slug_monotoneRoot(a.x, b.x, p1.x, xIn, xSign, tE, tX);
		g = vec2(xIn, slug_blossom(p1, p2, p3, tA, tA).y);
	}

	if((f.x + xIn) * xSign > 0.0) {
		tB = slug_monotoneRoot(a.x, b.x, p1.x, -xIn, xSign, tA, tX);
		h = vec2(-xIn, slug_blossom(p1, p2, p3, tB, tB).y);
	}

	float right = xSign > 0.0 ? f.y - h.y : g.y - e.y;

	return right + slug_underQuadratic(g, slug_blossom(p1, p2, p3, tA, tB), h);
}

float slug_extremum(float a, float b) {
	float t = a != 0.0 ? b / a : 1.0;

	return t > 0.0 && t < 1.0 ? t : 1.0;
}

// The term of the curve p1, p2, p3 (pixel units from the sample) over the rows [ya, yb].
float slug_curveArea(vec2 p1, vec2 p2, vec2 p3, float ya, float yb) {
	if(max(max(p1.y, p2.y), p3.y) <= ya || min(min(p1.y, p2.y), p3.y) >= yb) return 0.0;

	if(min(min(p1.x, p2.x), p3.x) >= 0.5) return clamp(p3.y, ya, yb) - clamp(p1.y, ya, yb);

	if(max(max(p1.x, p2.x), p3.x) <= -0.5) return 0.0;

	vec2 a = p1 - p2 * 2.0 + p3;
	vec2 b = p1 - p2;
	float sx = slug_extremum(a.x, b.x);
	float sy = slug_extremum(a.y, b.y);
	float s1 = min(sx, sy);
	float s2 = max(sx, sy);

	return slug_pieceArea(p1, p2, p3, 0.0, s1, ya, yb) + slug_pieceArea(p1, p2, p3, s1, s2, ya, yb) + slug_pieceArea(p1, p2, p3, s2, 1.0, ya, yb);
}

// One horizontal band list's terms over the rows [ya, yb], walked as slug_walkList walks it
// (backwards: the sum of the outline mirrored in x, negated), and how many curves it visited.
float slug_exactList(vec2 at, vec2 ppu, float ya, float yb, bool back, float span, uint base, uint curveBase, uvec2 list, inout uint iters) {
	vec2 scale = vec2(back ? -ppu.x : ppu.x, ppu.y);
	float area = 0.0;
	uvec4 refs = uvec4(0u);

	for(uint i = 0u; i < list.x; i++) {
		vec4 p12;
		vec2 p3;

		slug_listCurve(i, list, back, base, curveBase, at, refs, p12, p3);

		if(slug_walkEnds(max(max(p12.x, p12.z), p3.x), span, ppu.x, 0.5, back)) break;

		area += slug_curveArea(p12.xy * scale, p12.zw * scale, p3 * scale, ya, yb);
		iters++;
	}

	return back ? -area : area;
}

// The horizontal band of slot `slot` (the band itself without an indirection table).
uint slug_rowBand(uint slot, uvec4 data) {
#ifdef OSGSLUG_INDIRECT
	if((data.w & SLUG_INDIRECT_Y) != 0u) return slug_slotBand(slot, data.x, 0u);
#endif

	return slot;
}

// The exact coverage of the pixel square around `local`, 1 / ppu local units on a side: the
// constant cell's when the window is in one, else the pixel's rows cut by the bands (runs of
// slots of one band) they overlap, each band's list summed over its rows. A shape whose windings
// overlap gets the two rays (summed areas cannot apply its fill rule).
float slug_exactCoverage(vec2 local, vec2 ppu, vec4 bandXform, uvec4 data, vec4 walk, out uint iters) {
	if(slug_keepsCrossings(data)) return slug_coverage(local, ppu, bandXform, data, walk, iters);

	SlugBands b = slug_findBands(local, bandXform, data);

	iters = 0u;

#ifdef OSGSLUG_CELLS
	float cellCoverage = slug_constantCell(local, ppu, bandXform, data, b);

	if(cellCoverage >= 0.0) return cellCoverage;
#endif

	float halfPixel = 0.5 / ppu.y;
	float maxSlot = float((data.z >> 8u) & 0xFFu);
	uint last = uint(clamp((local.y + halfPixel) * bandXform.y + bandXform.w, 0.0, maxSlot));
	bool back = local.x < walk.x;
	float area = 0.0;
	float ya = -0.5;

	for(uint slot = uint(clamp((local.y - halfPixel) * bandXform.y + bandXform.w, 0.0, maxSlot)); slot <= last;) {
		uint band = slug_rowBand(slot, data);
		uint end = slot;

		while(end < last && slug_rowBand(end + 1u, data) == band) end++;

		float yb = end == last ? 0.5 : ((float(end + 1u) - bandXform.w) / bandXform.y - local.y) * ppu.y;

		area += slug_exactList(local, ppu, ya, yb, back, walk.z, data.x, data.y, slug_bandHeader(data.x, b.headerBase, band), iters);
		ya = yb;
		slot = end + 1u;
	}

	return min(abs(area), 1.0);
}

#endif
