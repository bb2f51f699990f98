// The vertex stage shared by both drawable paths: per-layer effects, then dynamic dilation.

uniform mat4 osg_ModelViewProjectionMatrix;
uniform vec2 osgSlug_viewportSize;  // pixels; set by the drawable at draw time
#ifdef OSGSLUG_EFFECTS
uniform float osg_SimulationTime;
#endif
#ifdef OSGSLUG_SUBDIVIDED
// A displaced mesh's object-space tangents: object units per shape-local unit along x and y.
layout(location = 9) in vec3 a_tangentX;
layout(location = 10) in vec3 a_tangentY;
#endif
#ifdef OSGSLUG_COLOR_GRADIENT
// The box (x0, y0, x1, y1; object units of the flat layout) over which a Text's color gradient
// spans this layer's glyph; x1 < x0: the layer takes no gradient.
layout(location = 11) in vec4 a_colorGradientBox;
out vec2 v_colorGradientUV;  // where the vertex lies in that box, [0, 1] inside it
flat out float v_colorGradientOn;
#endif

flat out vec4 v_color;
flat out vec4 v_bandXform;
flat out uvec4 v_shapeData;
flat out vec4 v_walk;
out vec2 v_local;
#ifdef OSGSLUG_GRADIENTS
flat out vec4 v_gradientMeta;
flat out vec4 v_gradientXform;
#endif
#if defined(OSGSLUG_SPREAD) || defined(OSGSLUG_FOCAL)
#define SLUG_GRADIENT_MODE
flat out vec4 v_gradientMode;
#endif
#ifdef OSGSLUG_DEBUG
out vec2 v_uv;
#endif

#ifdef OSGSLUG_LAYER_MASK
// Bit (layer index) of word (layer index / 32) shows that layer (bit 0 of word 0 is unused, as
// layers are 1-based); all words 0 shows every layer. OSGSLUG_LAYER_MASK = the word count. A
// hidden layer's quad collapses here, so its pixels cost nothing.
uniform int osgSlug_layerMask[OSGSLUG_LAYER_MASK];

bool slug_layerVisible(uint layer) {
	bool any = false;

	for(int i = 0; i < OSGSLUG_LAYER_MASK; i++) any = any || osgSlug_layerMask[i] != 0;

	uint word = layer / 32u;

	if(!any || word >= uint(OSGSLUG_LAYER_MASK)) return !any;

	return ((uint(osgSlug_layerMask[word]) >> (layer & 31u)) & 1u) != 0u;
}
#endif

#ifdef OSGSLUG_COLOR_GRADIENT
// From the dilated position, so that the fragment stage's bilinear color is exact at every pixel
// the quad covers (per-vertex colors interpolated over two triangles are not bilinear).
void slug_colorGradientVertex(vec3 position) {
	vec2 size = a_colorGradientBox.zw - a_colorGradientBox.xy;

	v_colorGradientOn = size.x >= 0.0 ? 1.0 : 0.0;
	v_colorGradientUV = vec2(size.x > 0.0 ? (position.x - a_colorGradientBox.x) / size.x : 0.5, size.y > 0.0 ? (position.y - a_colorGradientBox.y) / size.y : 0.5);
}
#endif

// How far outside a shape's box a sample can still see it, per axis, in units of the pixel's
// extent along that local axis (|grad local|, the fragment stage's 1 / ppu): half a pixel for
// the plain filter, for the exact area's box (half a pixel each way along both axes) and for
// text mode's samples (a quarter pixel from the center along each axis, with windows a quarter
// wide along their rays); footprint pieces up to half a pixel apart with windows up to half wide.
#if defined(OSGSLUG_FOOTPRINT)
const float SLUG_FRINGE = 1.0;
#else
const float SLUG_FRINGE = 0.5;
#endif

// Pixels added to every fringe: the rasterizer's snapping.
const float SLUG_FRINGE_MARGIN = 0.0625;

// Times the fringe is evaluated again where its pixels lie, and how far out: this many
// fringes from the corner.
const int SLUG_FRINGE_STEPS = 2;
const float SLUG_FRINGE_LOOKAHEAD = 3.0;

// Most stretch (see slug_fringe) allowed for a quad seen nearly edge on.
const float SLUG_MAX_STRETCH = 16.0;

// Effect ids (osgSlug/ShapeDrawable.hpp documents them): rigid rotation about the layer origin
// by simulation time * param radians per second, or by the angle param.
const uint SLUG_EFFECT_SPIN = 8u;
const uint SLUG_EFFECT_ROTATE = 9u;

// Screen pixels per object unit along the object-space direction e at p: the derivative of
// p's projected position (c = MVP p, d = MVP e).
vec2 slug_screenRate(vec3 p, vec3 e) {
	vec4 c = osg_ModelViewProjectionMatrix * vec4(p, 1.0);
	vec4 d = osg_ModelViewProjectionMatrix * vec4(e, 0.0);

	return c.w > 0.0 ? (d.xy * c.w - c.xy * d.w) / (c.w * c.w) * osgSlug_viewportSize * 0.5 : vec2(0.0);
}

// How far (object units along axisX and axisY) a sample near q still sees a shape beyond its
// box: the fragment stage's window along each local axis. With rateX and rateY the screen
// images of the axes, a pixel spans |rateY| / |rateX x rateY| along axisX: 1 / |rateX| when
// they are perpendicular, more when perspective or a rotation in a tilted plane shears them.
vec2 slug_fringe(vec3 q, vec3 axisX, vec3 axisY) {
	vec2 rateX = slug_screenRate(q, axisX);
	vec2 rateY = slug_screenRate(q, axisY);
	float lengthX = length(rateX);
	float lengthY = length(rateY);

	if(lengthX == 0.0 || lengthY == 0.0) return vec2(0.0);

	float area = max(abs(rateX.x * rateY.y - rateX.y * rateY.x), lengthX * lengthY / SLUG_MAX_STRETCH);

	return vec2(SLUG_FRINGE * lengthY / area + SLUG_FRINGE_MARGIN / lengthX, SLUG_FRINGE * lengthX / area + SLUG_FRINGE_MARGIN / lengthY);
}

// position: object-space vertex; local: its shape-local coordinate; uv: where it lies in the
// layer's mesh ([0, 1]^2; only the mesh's border dilates); worldPerLocal: object units per local
// unit of a flat layer; effect = (effectId, param); frame = the shape's (frameX, frameY,
// frameSize) in em; scale = em to object units, 0 hides the layer; layer: 1-based index.
void slug_emitVertex(vec3 position, vec2 local, vec2 uv, float worldPerLocal, vec2 effect, vec3 frame, float scale, uint layer) {
#ifdef OSGSLUG_LAYER_MASK
	if(!slug_layerVisible(layer)) scale = 0.0;
#endif

	if(scale == 0.0) {
		gl_Position = vec4(2.0, 2.0, 2.0, 1.0);  // outside the clip volume
		v_local = vec2(0.0);
#ifdef OSGSLUG_DEBUG
		v_uv = vec2(0.0);
#endif
#ifdef OSGSLUG_COLOR_GRADIENT
		slug_colorGradientVertex(position);
#endif
		return;
	}

#ifdef OSGSLUG_SUBDIVIDED
	vec3 tangentX = a_tangentX;
	vec3 tangentY = a_tangentY;
#else
	vec3 tangentX = vec3(worldPerLocal, 0.0, 0.0);
	vec3 tangentY = vec3(0.0, worldPerLocal, 0.0);
#endif

#ifdef OSGSLUG_EFFECTS
	uint effectId = uint(effect.x);

	if(effectId == SLUG_EFFECT_SPIN || effectId == SLUG_EFFECT_ROTATE) {
		float angle = effectId == SLUG_EFFECT_SPIN ? osg_SimulationTime * effect.y : effect.y;
		vec2 origin = position.xy - (frame.xy + local * frame.z) * scale;
		mat2 r = mat2(cos(angle), sin(angle), -sin(angle), cos(angle));

		position.xy = origin + r * (position.xy - origin);
		tangentX.xy = r * tangentX.xy;
		tangentY.xy = r * tangentY.xy;
	}
#endif

	vec2 outward = vec2(uv.x == 0.0 ? -1.0 : (uv.x == 1.0 ? 1.0 : 0.0), uv.y == 0.0 ? -1.0 : (uv.y == 1.0 ? 1.0 : 0.0));
	float lengthX = length(tangentX);
	float lengthY = length(tangentY);
	vec3 axisX = lengthX > 0.0 ? tangentX / lengthX : vec3(0.0);
	vec3 axisY = lengthY > 0.0 ? tangentY / lengthY : vec3(0.0);
	// The fringe at the corner, then where the fringe's pixels lie (perspective stretches the
	// footprint farther out, and the fragment stage takes its derivatives a pixel apart):
	// whichever reaches farthest.
	vec2 reach = slug_fringe(position, axisX, axisY);

	for(int i = 0; i < SLUG_FRINGE_STEPS; i++) {
		vec2 ahead = reach * SLUG_FRINGE_LOOKAHEAD;

		reach = max(reach, slug_fringe(position + axisX * (ahead.x * outward.x) + axisY * (ahead.y * outward.y), axisX, axisY));
	}

	float kx = outward.x != 0.0 && lengthX > 0.0 ? reach.x : 0.0;
	float ky = outward.y != 0.0 && lengthY > 0.0 ? reach.y : 0.0;

	position += axisX * (kx * outward.x) + axisY * (ky * outward.y);
	v_local = local + vec2(lengthX > 0.0 ? kx * outward.x / lengthX : 0.0, lengthY > 0.0 ? ky * outward.y / lengthY : 0.0);
#ifdef OSGSLUG_DEBUG
	v_uv = uv;
#endif
#ifdef OSGSLUG_COLOR_GRADIENT
	slug_colorGradientVertex(position);
#endif
	gl_Position = osg_ModelViewProjectionMatrix * vec4(position, 1.0);
}
