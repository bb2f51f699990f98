// The fragment stage shared by both drawable paths: coverage, color or gradient, premultiplied
// output, and the optional features (each compiled in only when its #define is set).

flat in vec4 v_color;          // straight RGBA
flat in vec4 v_bandXform;
flat in uvec4 v_shapeData;
flat in vec4 v_walk;           // (splitX, splitY, spanX, spanY): slug_walkList
in vec2 v_local;               // shape-local coordinate
#ifdef OSGSLUG_GRADIENTS
flat in vec4 v_gradientMeta;   // (gradientId, translation x, y, kind: see slug_gradientT)
flat in vec4 v_gradientXform;  // column-major 2x2: shape-local -> gradient space
#endif
#if defined(OSGSLUG_SPREAD) || defined(OSGSLUG_FOCAL)
flat in vec4 v_gradientMode;   // (spread: slug_spread, start circle center x: slug_focalT, 0, 0)
#endif
#ifdef OSGSLUG_DEBUG
in vec2 v_uv;                  // [0, 1] across the layer's quad
#endif
#ifdef OSGSLUG_COLOR_GRADIENT
in vec2 v_colorGradientUV;     // [0, 1] across the gradient's box
flat in float v_colorGradientOn;
// Straight RGBA at the box's top left, bottom left, bottom right and top right (osgText's order).
uniform vec4 osgSlug_colorGradientCorners[4];

// The premultiplied bilinear color at this pixel (white for a layer without the gradient); the
// box's edge color beyond it (the dilated fringe).
vec4 slug_colorGradient() {
	if(v_colorGradientOn == 0.0) return vec4(1.0);

	vec2 t = clamp(v_colorGradientUV, 0.0, 1.0);
	vec4 top = mix(osgSlug_colorGradientCorners[0], osgSlug_colorGradientCorners[3], t.x);
	vec4 bottom = mix(osgSlug_colorGradientCorners[1], osgSlug_colorGradientCorners[2], t.x);
	vec4 c = mix(bottom, top, t.y);

	return vec4(c.rgb * c.a, c.a);
}
#endif

out vec4 fragColor;

#ifdef OSGSLUG_GRADIENTS
uniform sampler2D osgSlug_gradientTexture; // RGBA8 premultiplied ramps, 256 texels per row

const float SLUG_GRADIENT_LINEAR = -1.0;
const float SLUG_GRADIENT_SWEEP = -2.0;
const float SLUG_TWO_PI = 6.28318530717958647692;

#ifdef OSGSLUG_FOCAL
// A two-circle radial's t at q, where the start circle has radius rho and center (f, 0) and the end
// circle is the unit circle: the largest root of A t^2 + 2 B t + C = 0 whose circle's radius is
// >= 0, `painted` false where there is none (composite_render.cpp's twoCircleParameter, line for
// line).
float slug_focalT(vec2 q, float f, float rho, out bool painted) {
	float delta = 1.0 - rho;
	vec2 p = vec2(q.x - f, q.y);
	float a = f * f - delta * delta;
	float b = p.x * f - rho * delta;
	float c = dot(p, p) - rho * rho;

	// The focal point on the end circle: 2 B t + C = 0.
	if(a == 0.0) {
		float t = -c / (2.0 * b);

		painted = b != 0.0 && rho + t * delta >= 0.0;

		return t;
	}

	float discriminant = b * b - a * c;
	float s = -b - (b >= 0.0 ? 1.0 : -1.0) * sqrt(max(discriminant, 0.0));
	float first = s / a;
	float second = s != 0.0 ? c / s : first;
	float high = max(first, second);
	float low = min(first, second);
	bool highReached = rho + high * delta >= 0.0;

	painted = discriminant >= 0.0 && (highReached || rho + low * delta >= 0.0);

	return highReached ? high : low;
}
#endif

// The gradient parameter of a local point (slughorn/gradient.hpp defines each kind):
// kind -1 linear t = q.x; kind -2 sweep t = angle(q) sqrt|det| / 2 pi; kind >= 0 radial with
// that start circle radius, concentric t = (|q| - r0) / (1 - r0), else slug_focalT. `painted`
// is false where a two-circle radial reaches no circle.
float slug_gradientT(vec2 local, out bool painted) {
	mat2 m = mat2(v_gradientXform.xy, v_gradientXform.zw);
	vec2 q = m * local + v_gradientMeta.yz;
	float kind = v_gradientMeta.w;

	painted = true;

	if(kind == SLUG_GRADIENT_LINEAR) return q.x;

	if(kind == SLUG_GRADIENT_SWEEP) {
		float angle = atan(q.y, q.x);

		if(angle < 0.0) angle += SLUG_TWO_PI;

		return angle * sqrt(abs(determinant(m))) / SLUG_TWO_PI;
	}

#ifdef OSGSLUG_FOCAL
	if(v_gradientMode.y != 0.0) return slug_focalT(q, v_gradientMode.y, kind, painted);
#endif

	return (length(q) - kind) / (1.0 - kind);
}

// t in [0, 1] for the ramp (slughorn::spreadParameter): clamped (pad), mirrored every other
// period (reflect, mode 1) or started over (repeat, mode 2).
float slug_spread(float t) {
#ifdef OSGSLUG_SPREAD
	if(v_gradientMode.x == 1.0) {
		float period = t - 2.0 * floor(t * 0.5);

		return period > 1.0 ? 2.0 - period : period;
	}

	if(v_gradientMode.x == 2.0) return t - floor(t);
#endif

	return clamp(t, 0.0, 1.0);
}

vec4 slug_gradientColor(vec2 local) {
	bool painted;
	float t = slug_spread(slug_gradientT(local, painted));
	// Rows past the gradients are a context's spare rows (AtlasTexture): the row count is the texture's.
	vec2 uv = vec2((t * 255.0 + 0.5) / 256.0, (v_gradientMeta.x - 0.5) / float(textureSize(osgSlug_gradientTexture, 0).y));
	vec4 color = texture(osgSlug_gradientTexture, uv);

	return painted ? color : vec4(0.0);
}
#endif

#ifdef OSGSLUG_TEXT
uniform bool osgSlug_stemDarken;
uniform float osgSlug_gamma;
#endif

// One sample's coverage under the StateSet's modes: the exact area (OSGSLUG_EXACT), text mode's
// four samples (slug_textGridCoverage), or the two rays; in text mode then stem darkening
// (thickens partially covered edges: c + c (1 - c) / 2) and the gamma exponent.
float slug_sampleCoverage(vec2 local, vec2 ppu, out uint iters) {
#if defined(OSGSLUG_EXACT)
	float c = slug_exactCoverage(local, ppu, v_bandXform, v_shapeData, v_walk, iters);
#elif defined(OSGSLUG_TEXT)
	float c = slug_textGridCoverage(local, ppu, v_bandXform, v_shapeData, v_walk, iters);
#else
	float c = slug_coverage(local, ppu, v_bandXform, v_shapeData, v_walk, iters);
#endif

#ifdef OSGSLUG_TEXT
	if(osgSlug_stemDarken) c = c + c * (1.0 - c) * 0.5;

	c = pow(c, osgSlug_gamma);
#endif

	return c;
}

// Pixels per local unit along each axis of a footprint spanned by stepX and stepY (the local
// steps of one pixel along screen x and y): the length of the coordinate's screen gradient,
// which is the CPU renderer's isotropic scale under any rotation.
vec2 slug_pixelsPerUnit(vec2 stepX, vec2 stepY) {
	return 1.0 / max(vec2(length(vec2(stepX.x, stepY.x)), length(vec2(stepX.y, stepY.y))), vec2(1e-30));
}

#ifdef OSGSLUG_FOOTPRINT
uniform int osgSlug_maxPieces;

// How much longer than wide a piece of a footprint may be.
const float SLUG_PIECE_ELONGATION = 4.0;

// Coverage of the pixel whose footprint in local units is the parallelogram spanned by stepX
// and stepY around `local`. The two axis-aligned ray filters describe a footprint up to a few
// times longer than wide; a longer one (steep perspective: 11 times at 85 degrees) lying
// diagonally in the shape blurs edges along it, so it is cut along its long side into pieces at
// most SLUG_PIECE_ELONGATION times longer than wide (up to osgSlug_maxPieces), each covered on
// its own, and averaged. Footprints in flat and moderately tilted views are one piece: the
// plain sample.
float slug_footprintCoverage(vec2 local, vec2 stepX, vec2 stepY, out uint iters) {
	bool xLonger = dot(stepX, stepX) >= dot(stepY, stepY);
	vec2 major = xLonger ? stepX : stepY;
	float area = abs(stepX.x * stepY.y - stepX.y * stepY.x);
	float pieces = clamp(ceil(dot(major, major) / max(area, 1e-30) / SLUG_PIECE_ELONGATION), 1.0, float(osgSlug_maxPieces));
	vec2 pieceX = xLonger ? stepX / pieces : stepX;
	vec2 pieceY = xLonger ? stepY : stepY / pieces;
	vec2 ppu = slug_pixelsPerUnit(pieceX, pieceY);
	float sum = 0.0;

	iters = 0u;

	for(float i = 0.0; i < pieces; i += 1.0) {
		vec2 at = local + major * ((i + 0.5) / pieces - 0.5);
		uint n;

		sum += slug_sampleCoverage(at, ppu, n);
		iters += n;
	}

	return sum / pieces;
}
#endif

#ifdef OSGSLUG_DEBUG
uniform int osgSlug_debugMode;

// Half a pixel either side of the sample along each axis: true where the band changes.
bvec2 slug_onBandEdge(vec2 local, vec2 pixel) {
	SlugBands lo = slug_findBands(local - pixel * 0.5, v_bandXform, v_shapeData);
	SlugBands hi = slug_findBands(local + pixel * 0.5, v_bandXform, v_shapeData);

	return bvec2(lo.bandX != hi.bandX, lo.bandY != hi.bandY);
}

vec3 slug_heat(uint iters) {
	float t = clamp(float(iters) / 32.0, 0.0, 1.0);

	return t < 0.5 ? mix(vec3(0.0, 0.0, 1.0), vec3(0.0, 1.0, 0.0), t * 2.0) : mix(vec3(0.0, 1.0, 0.0), vec3(1.0, 0.0, 0.0), t * 2.0 - 1.0);
}

vec3 slug_hashColor(vec4 v) {
	uvec4 bits = floatBitsToUint(v);
	uint h = bits.x * 73856093u ^ bits.y * 19349663u ^ bits.z * 83492791u ^ bits.w * 2654435761u;

	h ^= h >> 13u;
	h *= 0x5bd1e995u;
	h ^= h >> 15u;

	return vec3(float(h & 255u), float((h >> 8u) & 255u), float((h >> 16u) & 255u)) / 255.0 * 0.75 + 0.25;
}
#endif

void main() {
	// The pixel's footprint in local units (derivatives taken here, in uniform control flow).
	vec2 stepX = dFdx(v_local);
	vec2 stepY = dFdy(v_local);
	vec2 ppu = slug_pixelsPerUnit(stepX, stepY);
	uint iters;
#ifdef OSGSLUG_FOOTPRINT
	float coverage = slug_footprintCoverage(v_local, stepX, stepY, iters);
#else
	float coverage = slug_sampleCoverage(v_local, ppu, iters);
#endif

#ifdef OSGSLUG_GRADIENTS
	vec4 color = v_gradientMeta.x > 0.0 ? slug_gradientColor(v_local) * v_color.a : vec4(v_color.rgb * v_color.a, v_color.a);
#else
	vec4 color = vec4(v_color.rgb * v_color.a, v_color.a);
#endif
#ifdef OSGSLUG_COLOR_GRADIENT
	// Multiplies the layer's color: premultiplied, the product of the two premultiplied colors.
	color *= slug_colorGradient();
#endif

	fragColor = color * coverage;

#ifdef OSGSLUG_DEBUG
	if(osgSlug_debugMode != 0) {
		vec2 pixel = 1.0 / ppu;
		bvec2 edge = slug_onBandEdge(v_local, pixel);

		if(osgSlug_debugMode == 1) {
			SlugBands b = slug_findBands(v_local, v_bandXform, v_shapeData);
			float cell = ((b.bandX + b.bandY) & 1u) == 0u ? 0.25 : 0.5;

			fragColor = vec4(vec3(cell) * (1.0 - fragColor.a) + fragColor.rgb, 1.0);  // the shape over the checker
		}

		else if(osgSlug_debugMode == 2) {
			if(any(edge)) fragColor = vec4(vec3(1.0) - fragColor.rgb, 1.0);
		}

		else if(osgSlug_debugMode == 3) {
			vec2 border = min(v_uv, 1.0 - v_uv) / fwidth(v_uv);

			if(min(border.x, border.y) < 1.0) fragColor = vec4(slug_hashColor(v_bandXform), 1.0);
		}

		else if(osgSlug_debugMode == 4 || osgSlug_debugMode == 5) {
			fragColor = vec4(slug_heat(iters), 1.0);

			if(osgSlug_debugMode == 5 && any(edge)) fragColor = vec4(1.0);
		}

		else if(osgSlug_debugMode == 6) {
			fragColor += vec4(0.5) * (1.0 - fragColor.a);  // the shape over half white: every quad pixel shows
		}

		return;
	}
#endif

	if(fragColor.a == 0.0) discard;
}
