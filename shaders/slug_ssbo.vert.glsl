// SSBO path (GL 4.3): two attributes; shape data from binding 0, layer data from binding 1.

layout(location = 0) in vec4 a_position;  // xyz object-space corner, w = 1-based layer index
layout(location = 1) in vec4 a_emCoord;   // xy shape-local coordinate, zw corner uv

struct SlugShape {
	vec4 bandXform;
	uvec4 data;
	vec4 frame;  // (frameX, frameY, frameSize, 0) in em
	vec4 walk;   // (splitX, splitY, spanX, spanY): slug_walkList
};

layout(std430, binding = 0) readonly buffer SlugShapeBuffer {
	SlugShape osgSlug_shapes[];
};

// Per layer 5 vec4: color, gradientMeta, gradientXform, effectData (effectId, shape index,
// em-to-object scale (0 hides the layer), effect param), gradientMode (osgSlug/LayerRecord.hpp).
layout(std430, binding = 1) readonly buffer SlugLayerBuffer {
	vec4 osgSlug_layers[];
};

void main() {
	uint layer = uint(a_position.w);
	uint at = (layer - 1u) * 5u;
	vec4 effectData = osgSlug_layers[at + 3u];
	SlugShape shape = osgSlug_shapes[uint(effectData.y)];

	v_color = osgSlug_layers[at];
#ifdef OSGSLUG_GRADIENTS
	v_gradientMeta = osgSlug_layers[at + 1u];
	v_gradientXform = osgSlug_layers[at + 2u];
#endif
#ifdef SLUG_GRADIENT_MODE
	v_gradientMode = osgSlug_layers[at + 4u];
#endif
	v_bandXform = shape.bandXform;
	v_shapeData = shape.data;
	v_walk = shape.walk;

	slug_emitVertex(a_position.xyz, a_emCoord.xy, a_emCoord.zw, effectData.z * shape.frame.z, effectData.xw, shape.frame.xyz, effectData.z, layer);
}
