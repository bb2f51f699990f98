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

flat out vec4 v_color;
flat out vec4 v_bandXform;
flat out uvec4 v_shapeData;
out vec2 v_local;
#ifdef OSGSLUG_GRADIENTS
flat out vec4 v_gradientMeta;
flat out vec4 v_gradientXform;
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

// How far a half-pixel-and-a-quarter fringe reaches: coverage is nonzero up to half a pixel
// outside an edge, and the quarter absorbs the rasterizer's rounding.
const float SLUG_DILATION_PIXELS = 0.75;

// Effect ids (osgSlug/ShapeDrawable.hpp documents them): rigid rotation about the layer origin
// by simulation time * param radians per second, or by the angle param.
const uint SLUG_EFFECT_SPIN = 8u;
const uint SLUG_EFFECT_ROTATE = 9u;

// Distance along the object-space unit direction e that moves p by `pixels` on screen, exactly
// under perspective: with c = MVP p and d = MVP e, the screen offset of p + k e is
// k L / (c.w (c.w + k d.w)) pixels, L = |screen-scaled (d.xy c.w - c.xy d.w)|.
float slug_dilation(vec3 p, vec3 e, float pixels) {
	vec4 c = osg_ModelViewProjectionMatrix * vec4(p, 1.0);
	vec4 d = osg_ModelViewProjectionMatrix * vec4(e, 0.0);
	float l = length((d.xy * c.w - c.xy * d.w) * osgSlug_viewportSize * 0.5);
	float denominator = l - pixels * c.w * d.w;

	return c.w > 0.0 && denominator > 0.0 ? pixels * c.w * c.w / denominator : 0.0;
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
	float kx = outward.x != 0.0 && lengthX > 0.0 ? slug_dilation(position, axisX, SLUG_DILATION_PIXELS) : 0.0;
	float ky = outward.y != 0.0 && lengthY > 0.0 ? slug_dilation(position, axisY, SLUG_DILATION_PIXELS) : 0.0;

	position += axisX * (kx * outward.x) + axisY * (ky * outward.y);
	v_local = local + vec2(lengthX > 0.0 ? kx * outward.x / lengthX : 0.0, lengthY > 0.0 ? ky * outward.y / lengthY : 0.0);
#ifdef OSGSLUG_DEBUG
	v_uv = uv;
#endif
	gl_Position = osg_ModelViewProjectionMatrix * vec4(position, 1.0);
}
