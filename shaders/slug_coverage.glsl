// The Slug coverage library: band decode and the two-ray coverage, line for line the same math
// as slughorn/src/render/coverage_math.hpp and slughorn/src/render/render.cpp (see slughorn/FORMAT.md for the
// texture layout). Any change here is a change there.

uniform sampler2D osgSlug_curveTexture;  // RGBA32F, texelFetch only
uniform usampler2D osgSlug_bandTexture;  // RGBA16UI

// log2 of the atlas width (both textures share it): the atlas StateSet's #define, so a texel's
// address is a constant mask and shift. Without it (osgUtil::GLObjectsVisitor precompiles
// programs without the StateSets' defines; a drawable without the atlas state has no textures
// either) the variant compiles but reads nothing useful.
#ifndef OSGSLUG_WIDTH_SHIFT
#define OSGSLUG_WIDTH_SHIFT 0
#endif
const uint SLUG_WIDTH_SHIFT = uint(OSGSLUG_WIDTH_SHIFT);

// One shape of the atlas shape buffer (binding 0), or the GL3 path's flat attributes:
//   bandXform = (bandScaleX, bandScaleY, bandOffsetX, bandOffsetY)
//   data.x = band block base (linear texel), data.y = curve base (linear texel),
//   data.z = bandMaxX | bandMaxY << 8 | cell table texel << 16 (0: none),
//   data.w = flags | first band header texel << 8 | horizontal band count << 16
//   (flag bit 0: X indirect, bit 1: Y indirect, bit 2: even-odd fill, bit 3: windings overlap)
//   walk = (splitX, splitY, spanX, spanY): a sample below the split on an axis casts that
//   axis' ray backwards, walking its list from the end (slughorn/ray_walk.hpp)
// Code for a flag is compiled in only when some shape of the drawable has it (OSGSLUG_INDIRECT,
// OSGSLUG_EVEN_ODD, OSGSLUG_OVERLAPS, and OSGSLUG_CELLS for cell tables).
const uint SLUG_INDIRECT_X = 1u;
const uint SLUG_INDIRECT_Y = 2u;
const uint SLUG_EVEN_ODD = 4u;
const uint SLUG_OVERLAPS = 8u;
const uint SLUG_INDIRECTION_TEXELS = 8u;

ivec2 slug_texel(uint linear) {
	return ivec2(int(linear & ((1u << SLUG_WIDTH_SHIFT) - 1u)), int(linear >> SLUG_WIDTH_SHIFT));
}

uvec4 slug_bandTexel(uint base, uint texel) {
	return texelFetch(osgSlug_bandTexture, slug_texel(base + texel), 0);
}

vec4 slug_curveTexel(uint base, uint ref) {
	return texelFetch(osgSlug_curveTexture, slug_texel(base + ref), 0);
}

uint slug_component(uvec4 texel, uint i) {
	return i == 0u ? texel.x : (i == 1u ? texel.y : (i == 2u ? texel.z : texel.w));
}

// The band of an indirection slot, from the axis' 32-slot table.
uint slug_slotBand(uint slot, uint base, uint tableTexel) {
	return slug_component(slug_bandTexel(base, tableTexel + slot / 4u), slot & 3u);
}

// The band of a local coordinate on one axis: direct, or through the axis' 32-slot table when
// `data` has the axis' indirect flag.
uint slug_bandIndex(float local, float scale, float offset, uint maxBand, uint indirectFlag, uvec4 data, uint tableTexel) {
	uint index = uint(clamp(local * scale + offset, 0.0, float(maxBand)));

#ifdef OSGSLUG_INDIRECT
	if((data.w & indirectFlag) != 0u) index = slug_slotBand(index, data.x, tableTexel);
#endif

	return index;
}

// Band header `index`: (curve count, list texel from the block start).
uvec2 slug_bandHeader(uint base, uint headerBase, uint index) {
	uvec4 texel = slug_bandTexel(base, headerBase + index / 2u);

	return (index & 1u) == 0u ? texel.xy : texel.zw;
}

// Up to 4 crossings of one ray are kept inside the sample's pixel (|r| < 0.5 pixel) to apply
// the fill rule there (coverage_math.hpp says why; beyond 4, the one nearest a pixel side goes to
// that side); free slots hold position -0.5 and no winding change, so they sort last and add
// nothing.
struct SlugRay {
	float beyond;
	vec4 pos;
	vec4 side;
	uint count;
	float wgt;
};

SlugRay slug_emptyRay() {
	return SlugRay(0.0, vec4(-0.5), vec4(0.0), 0u, 0.0);
}

// A kept crossing (slug_addRoot adds the others).
void slug_addCrossing(inout SlugRay ray, float r, float side) {
	if(r >= 0.5) ray.beyond += side;

	else if(r > -0.5) {
		if(ray.count < 4u) {
			ray.pos[ray.count] = r;
			ray.side[ray.count] = side;
			ray.count++;
		}

		else {
			vec4 reach = abs(ray.pos);
			int farthest = reach.x >= max(reach.y, max(reach.z, reach.w)) ? 0 : (reach.y >= max(reach.z, reach.w) ? 1 : (reach.z >= reach.w ? 2 : 3));
			float p = r;
			float w = side;

			if(reach[farthest] > abs(r)) {
				p = ray.pos[farthest];
				w = ray.side[farthest];
				ray.pos[farthest] = r;
				ray.side[farthest] = side;
			}

			if(p >= 0.0) ray.beyond += w;
		}
	}

	ray.wgt = max(ray.wgt, clamp(1.0 - abs(r) * 2.0, 0.0, 1.0));
}

// Adds a curve's root at r (pixels along the ray) with winding change `side` to the ray when
// `crossing` (its bit of the root code). Unless kept, its filtered part is added through selects
// rather than under a branch: where both sides of a branch run (llvmpipe) that is fewer
// instructions, and the sums are the same (beyond starts at +0 and never becomes -0, so adding a
// signed zero changes nothing; wgt >= 0).
void slug_addRoot(inout SlugRay ray, bool crossing, float r, float side, bool keep) {
	if(keep) {
		if(crossing) slug_addCrossing(ray, r, side);
	}

	else {
		ray.beyond += side * (crossing ? clamp(r + 0.5, 0.0, 1.0) : 0.0);
		ray.wgt = max(ray.wgt, crossing ? clamp(1.0 - abs(r) * 2.0, 0.0, 1.0) : 0.0);
	}
}

uint slug_calcRootCode(float y1, float y2, float y3) {
	uint i1 = floatBitsToUint(y1) >> 31u;
	uint i2 = floatBitsToUint(y2) >> 30u;
	uint i3 = floatBitsToUint(y3) >> 29u;
	uint shift = (i2 & 2u) | (i1 & ~2u);

	shift = (i3 & 4u) | (shift & ~4u);

	return (0x2E74u >> shift) & 0x0101u;
}

// t is computed whatever the result (no early return: a branch both of whose sides run costs more
// than the few operations); it is used only when the result is true.
bool slug_solveRoots(float a, float b, float c, uint code, out vec2 t) {
	float disc = b * b - a * c;
	float d = sqrt(max(disc, 0.0));
	float q = b >= 0.0 ? b + d : b - d;
	float rootQ = q / a;
	float rootC = q != 0.0 ? c / q : 0.0;

	t = b >= 0.0 ? vec2(rootC, rootQ) : vec2(rootQ, rootC);

	return code != 0x0101u || disc > 0.0;
}

// A curve's crossings of the horizontal ray from the origin of p12 and p3 towards +x: their
// codes (slug_calcRootCode: bit 0 a rising crossing at r.x, bit 8 a falling one at r.y; 0 none)
// and their distances along the ray times ppu.
uint slug_horizontalRoots(vec4 p12, vec2 p3, float ppu, out vec2 r) {
	uint code = slug_calcRootCode(p12.y, p12.w, p3.y);
	float ay = p12.y - p12.w * 2.0 + p3.y;
	float by = p12.y - p12.w;
	float ax = p12.x - p12.z * 2.0 + p3.x;
	float bx = p12.x - p12.z;
	vec2 t;
	// Computed whatever the code (GPUs run both sides of a short branch anyway); masked after.
	bool solved = slug_solveRoots(ay, by, p12.y, code, t) && code != 0u;

	r = vec2((ax * t.x - bx * 2.0) * t.x + p12.x, (ax * t.y - bx * 2.0) * t.y + p12.x) * ppu;

	return solved ? code : 0u;
}

// The same for the vertical ray towards +y (bit 0 then counts -1, bit 8 +1).
uint slug_verticalRoots(vec4 p12, vec2 p3, float ppu, out vec2 r) {
	uint code = slug_calcRootCode(p12.x, p12.z, p3.x);
	float ax = p12.x - p12.z * 2.0 + p3.x;
	float bx = p12.x - p12.z;
	float ay = p12.y - p12.w * 2.0 + p3.y;
	float by = p12.y - p12.w;
	vec2 t;
	bool solved = slug_solveRoots(ax, bx, p12.x, code, t) && code != 0u;

	r = vec2((ay * t.x - by * 2.0) * t.x + p12.y, (ay * t.y - by * 2.0) * t.y + p12.y) * ppu;

	return solved ? code : 0u;
}

float slug_filled(float winding, bool evenOdd) {
	return evenOdd ? mod(abs(winding), 2.0) : min(abs(winding), 1.0);
}

// Orders two kept crossings by descending position.
void slug_order(inout float pa, inout float sa, inout float pb, inout float sb) {
	if(pa < pb) {
		float p = pa;
		float w = sa;

		pa = pb;
		sa = sb;
		pb = p;
		sb = w;
	}
}

float slug_rayCoverage(SlugRay ray, bool evenOdd) {
	if(ray.count == 0u) return slug_filled(ray.beyond, evenOdd);

	if(ray.count == 1u) return (0.5 - ray.pos.x) * slug_filled(ray.beyond, evenOdd) + (ray.pos.x + 0.5) * slug_filled(ray.beyond + ray.side.x, evenOdd);

	// A sorting network of the 4 slots (5 comparators).
	slug_order(ray.pos.x, ray.side.x, ray.pos.y, ray.side.y);
	slug_order(ray.pos.z, ray.side.z, ray.pos.w, ray.side.w);
	slug_order(ray.pos.x, ray.side.x, ray.pos.z, ray.side.z);
	slug_order(ray.pos.y, ray.side.y, ray.pos.w, ray.side.w);
	slug_order(ray.pos.y, ray.side.y, ray.pos.z, ray.side.z);

	// Walk from the far side of the pixel back to the near one.
	float winding = ray.beyond;
	float edge = 0.5;
	float coverage = 0.0;

	for(int i = 0; i < 4; i++) {
		coverage += (edge - ray.pos[i]) * slug_filled(winding, evenOdd);
		winding += ray.side[i];
		edge = ray.pos[i];
	}

	return coverage + (edge + 0.5) * slug_filled(winding, evenOdd);
}

float slug_combine(float xcov, float ycov, SlugRay x, SlugRay y) {
	return clamp(max((xcov * x.wgt + ycov * y.wgt) / max(x.wgt + y.wgt, 1.0 / 65536.0), min(xcov, ycov)), 0.0, 1.0);
}

// The shape's flags as the variant compiles them: false where no shape of the drawable has the
// flag (the #define is off), so the compiler drops the code they select.
bool slug_keepsCrossings(uvec4 data) {
#ifdef OSGSLUG_OVERLAPS
	return (data.w & SLUG_OVERLAPS) != 0u;
#else
	return false;
#endif
}

bool slug_evenOdd(uvec4 data) {
#ifdef OSGSLUG_EVEN_ODD
	return (data.w & SLUG_EVEN_ODD) != 0u;
#else
	return false;
#endif
}

// Where a sample's bands are: the header texel base and both band indices.
struct SlugBands {
	uint headerBase;
	uint bandX;
	uint bandY;
	uint bandsY;
	uint tableX;
};

SlugBands slug_findBands(vec2 local, vec4 bandXform, uvec4 data) {
	SlugBands b;

	// The X table follows the Y table when there is one.
	b.tableX = (data.w & SLUG_INDIRECT_Y) != 0u ? SLUG_INDIRECTION_TEXELS : 0u;
	b.headerBase = (data.w >> 8u) & 0xFFu;
	b.bandsY = data.w >> 16u;
	b.bandY = slug_bandIndex(local.y, bandXform.y, bandXform.w, (data.z >> 8u) & 0xFFu, SLUG_INDIRECT_Y, data, 0u);
	b.bandX = slug_bandIndex(local.x, bandXform.x, bandXform.z, data.z & 0xFFu, SLUG_INDIRECT_X, data, b.tableX);

	return b;
}

// The coverage of the sample's cell when the cell is constant (no curve reaches it) and the
// filter window, half a pixel each way on both rays, stays inside it: no curve can cross the
// window, so both rays would find the cell's winding. Else -1. (The window's ends are compared
// by band index or slot; slots are looked up only when they differ.)
#ifdef OSGSLUG_CELLS
float slug_constantCell(vec2 local, vec2 ppu, vec4 bandXform, uvec4 data, SlugBands b) {
	uint cellBase = data.z >> 16u;

	if(cellBase == 0u) return -1.0;

	vec2 index = local * bandXform.xy + bandXform.zw;
	vec2 reach = 0.5 * bandXform.xy / ppu;

	// A window wider than half a band (or slot) seldom fits: not worth the lookups.
	if(max(reach.x, reach.y) > 0.25) return -1.0;

	vec2 maxIndex = vec2(float(data.z & 0xFFu), float((data.z >> 8u) & 0xFFu));
	uvec2 lo = uvec2(clamp(index - reach, vec2(0.0), maxIndex));
	uvec2 hi = uvec2(clamp(index + reach, vec2(0.0), maxIndex));
#ifdef OSGSLUG_INDIRECT
	bool inX = lo.x == hi.x || ((data.w & SLUG_INDIRECT_X) != 0u && slug_slotBand(lo.x, data.x, b.tableX) == slug_slotBand(hi.x, data.x, b.tableX));
	bool inY = lo.y == hi.y || ((data.w & SLUG_INDIRECT_Y) != 0u && slug_slotBand(lo.y, data.x, 0u) == slug_slotBand(hi.y, data.x, 0u));
#else
	bool inX = lo.x == hi.x;
	bool inY = lo.y == hi.y;
#endif

	if(!(inX && inY)) return -1.0;

	uint cell = b.bandX * b.bandsY + b.bandY;
	uint state = (slug_component(slug_bandTexel(data.x, cellBase + cell / 32u), (cell / 8u) & 3u) >> ((cell & 7u) * 2u)) & 3u;

	return state == 0u ? -1.0 : float(state >> 1u);
}
#endif

// Curve i of a band list's walk (counted from the list's end when `back`), relative to `at`:
// (p1, p2) and p3. `refs` is the texel of four references the walk is in, fetched where the walk
// enters one (a backward walk enters the partly used last texel first): fewer instructions on
// llvmpipe than a loop over texels with an inner one over their references, and only one fetch
// in four on the chain from curve to curve (fetching each curve's reference is 2% cheaper on
// llvmpipe but puts a fetch before every curve).
void slug_listCurve(uint i, uvec2 list, bool back, uint base, uint curveBase, vec2 at, inout uvec4 refs, out vec4 p12, out vec2 p3) {
	uint entry = back ? list.x - 1u - i : i;

	if(i == 0u || (entry & 3u) == (back ? 3u : 0u)) refs = slug_bandTexel(base, list.y + entry / 4u);

	uint ref = slug_component(refs, entry & 3u);

	p12 = slug_curveTexel(curveBase, ref) - vec4(at, at);
	p3 = slug_curveTexel(curveBase, ref + 1u).xy - at;
}

// True where a walk stops, at a curve whose reach along the ray (its largest coordinate there,
// relative to the sample) is `reach`: forward, the first curve more than `window` pixels behind
// the ray (the lists are sorted by descending reach); backward, the first whose reach less `span`
// is more than `window` ahead (every curve before it starts ahead too).
bool slug_walkEnds(float reach, float span, float ppu, float window, bool back) {
	return back ? (reach - span) * ppu > window : reach * ppu < -window;
}

// One band list (count, texel) walked by a ray from `at`, shared, when `pair`, by two samples
// `offset` either side of it along the ray (each crossing is placed for both; else only `before`
// gets it, at offset 0). `horizontal` picks the ray: toward +x (+y) from the list's first curve,
// or with `back` toward -x (-y) from its last, which is the forward ray of the mirrored outline:
// positions and winding changes negate. The walk ends (slug_walkEnds) at the first curve behind
// both samples' windows, or walking back, at the first ahead of them.
// keep: false for a shape whose every region has winding 0 or one common +-1 (flag bit 3
// clear), and for every shape when OSGSLUG_OVERLAPS is not defined: each crossing then just adds
// its filtered part to `beyond`, and the compiler drops the slots.
void slug_walkList(vec2 at, float ppu, float offset, bool pair, bool horizontal, bool back, float span, uint base, uint curveBase, uvec2 list, bool keep,
	inout SlugRay before, inout SlugRay after, inout uint iters) {
	float dir = back ? -1.0 : 1.0;
	// A horizontal ray's first root rises (+1), a vertical one's falls (-1).
	float first = horizontal ? dir : -dir;
	float window = 0.5 + offset;
	uvec4 refs = uvec4(0u);

	for(uint i = 0u; i < list.x; i++) {
		vec4 p12;
		vec2 p3;

		slug_listCurve(i, list, back, base, curveBase, at, refs, p12, p3);

		float reach = horizontal ? max(max(p12.x, p12.z), p3.x) : max(max(p12.y, p12.w), p3.y);

		if(slug_walkEnds(reach, span, ppu, window, back)) break;

		vec2 r;
		uint code = horizontal ? slug_horizontalRoots(p12, p3, ppu, r) : slug_verticalRoots(p12, p3, ppu, r);

		slug_addRoot(before, (code & 1u) != 0u, (r.x + offset) * dir, first, keep);
		slug_addRoot(before, code > 1u, (r.y + offset) * dir, -first, keep);

		if(pair) {
			slug_addRoot(after, (code & 1u) != 0u, (r.x - offset) * dir, first, keep);
			slug_addRoot(after, code > 1u, (r.y - offset) * dir, -first, keep);
		}

		iters++;
	}
}

// Coverage at a shape-local point; ppu = pixels per local unit along x (horizontal ray) and y.
float slug_coverage(vec2 local, vec2 ppu, vec4 bandXform, uvec4 data, vec4 walk, out uint iters) {
	SlugBands b = slug_findBands(local, bandXform, data);

	iters = 0u;

#ifdef OSGSLUG_CELLS
	float cellCoverage = slug_constantCell(local, ppu, bandXform, data, b);

	if(cellCoverage >= 0.0) return cellCoverage;
#endif

	bool keep = slug_keepsCrossings(data);
	bool evenOdd = slug_evenOdd(data);

	SlugRay x = slug_emptyRay();
	SlugRay y = slug_emptyRay();
	SlugRay unused = slug_emptyRay();

	slug_walkList(local, ppu.x, 0.0, false, true, local.x < walk.x, walk.z, data.x, data.y, slug_bandHeader(data.x, b.headerBase, b.bandY), keep, x, unused, iters);
	slug_walkList(local, ppu.y, 0.0, false, false, local.y < walk.y, walk.w, data.x, data.y, slug_bandHeader(data.x, b.headerBase, b.bandsY + b.bandX), keep, y,
		unused, iters);

	return slug_combine(slug_rayCoverage(x, evenOdd), slug_rayCoverage(y, evenOdd), x, y);
}

#ifdef OSGSLUG_TEXT
// Text mode's four samples: a 2 x 2 grid a quarter pixel from `local` along the local axes,
// each filtered over half a pixel, so together they integrate the pixel more closely than one
// sample. The two samples of a row share its horizontal ray (one band list, one root solve per
// curve, the crossing placed for each, half a filter unit, a quarter pixel, either side) and the
// two of a column its vertical ray: the four cost about two plain samples' curve work. Returns
// their mean coverage.
float slug_textGridCoverage(vec2 local, vec2 ppu, vec4 bandXform, uvec4 data, vec4 walk, out uint iters) {
	SlugBands b = slug_findBands(local, bandXform, data);

	iters = 0u;

#ifdef OSGSLUG_CELLS
	// The whole pixel's window in one constant cell: every sample's is.
	float cellCoverage = slug_constantCell(local, ppu, bandXform, data, b);

	if(cellCoverage >= 0.0) return cellCoverage;
#endif

	bool keep = slug_keepsCrossings(data);
	bool evenOdd = slug_evenOdd(data);

	uint base = data.x;
	uint curveBase = data.y;
	// Filter units (half pixels) per local unit.
	vec2 ppu2 = ppu * 2.0;
	vec2 quarter = 0.25 / ppu;
	vec2 below = vec2(local.x, local.y - quarter.y);
	vec2 above = vec2(local.x, local.y + quarter.y);
	vec2 left = vec2(local.x - quarter.x, local.y);
	vec2 right = vec2(local.x + quarter.x, local.y);
	uint maxY = (data.z >> 8u) & 0xFFu;
	uint maxX = data.z & 0xFFu;
	// Samples: (left, below), (right, below), (left, above), (right, above); each has the
	// horizontal ray of its row and the vertical ray of its column.
	SlugRay belowLeft = slug_emptyRay();
	SlugRay belowRight = slug_emptyRay();
	SlugRay aboveLeft = slug_emptyRay();
	SlugRay aboveRight = slug_emptyRay();
	SlugRay leftBelow = slug_emptyRay();
	SlugRay leftAbove = slug_emptyRay();
	SlugRay rightBelow = slug_emptyRay();
	SlugRay rightAbove = slug_emptyRay();
	bool backX = local.x < walk.x;
	bool backY = local.y < walk.y;

	slug_walkList(below, ppu2.x, 0.5, true, true, backX, walk.z, base, curveBase,
		slug_bandHeader(base, b.headerBase, slug_bandIndex(below.y, bandXform.y, bandXform.w, maxY, SLUG_INDIRECT_Y, data, 0u)), keep, belowLeft, belowRight, iters);
	slug_walkList(above, ppu2.x, 0.5, true, true, backX, walk.z, base, curveBase,
		slug_bandHeader(base, b.headerBase, slug_bandIndex(above.y, bandXform.y, bandXform.w, maxY, SLUG_INDIRECT_Y, data, 0u)), keep, aboveLeft, aboveRight, iters);
	slug_walkList(left, ppu2.y, 0.5, true, false, backY, walk.w, base, curveBase,
		slug_bandHeader(base, b.headerBase, b.bandsY + slug_bandIndex(left.x, bandXform.x, bandXform.z, maxX, SLUG_INDIRECT_X, data, b.tableX)), keep, leftBelow,
		leftAbove, iters);
	slug_walkList(right, ppu2.y, 0.5, true, false, backY, walk.w, base, curveBase,
		slug_bandHeader(base, b.headerBase, b.bandsY + slug_bandIndex(right.x, bandXform.x, bandXform.z, maxX, SLUG_INDIRECT_X, data, b.tableX)), keep, rightBelow,
		rightAbove, iters);

	float sum = slug_combine(slug_rayCoverage(belowLeft, evenOdd), slug_rayCoverage(leftBelow, evenOdd), belowLeft, leftBelow);

	sum += slug_combine(slug_rayCoverage(belowRight, evenOdd), slug_rayCoverage(rightBelow, evenOdd), belowRight, rightBelow);
	sum += slug_combine(slug_rayCoverage(aboveLeft, evenOdd), slug_rayCoverage(leftAbove, evenOdd), aboveLeft, leftAbove);
	sum += slug_combine(slug_rayCoverage(aboveRight, evenOdd), slug_rayCoverage(rightAbove, evenOdd), aboveRight, rightAbove);

	return sum * 0.25;
}
#endif
