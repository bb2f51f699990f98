// GL3 path (GL 3.3): every per-layer and per-shape value as a vertex attribute (the same for
// the four corners of a quad).

layout(location = 0) in vec4 a_position;       // xyz object-space corner, w = 1-based layer index
layout(location = 1) in vec4 a_emCoord;        // xy shape-local coordinate, zw corner uv
layout(location = 2) in vec4 a_color;          // straight RGBA
layout(location = 3) in vec4 a_bandXform;
layout(location = 4) in uvec4 a_shapeData;
layout(location = 5) in vec4 a_effectData;     // (effectId, 0, em-to-object scale, effect param)
layout(location = 6) in vec4 a_gradientMeta;
layout(location = 7) in vec4 a_gradientXform;
layout(location = 8) in vec4 a_frame;          // (frameX, frameY, frameSize, 0) in em
layout(location = 12) in vec4 a_walk;          // (splitX, splitY, spanX, spanY); 9 to 11 are the drawable's (slug_vertex.glsl)
layout(location = 13) in vec4 a_gradientMode;

void main() {
	v_color = a_color;
#ifdef OSGSLUG_GRADIENTS
	v_gradientMeta = a_gradientMeta;
	v_gradientXform = a_gradientXform;
#endif
#ifdef SLUG_GRADIENT_MODE
	v_gradientMode = a_gradientMode;
#endif
	v_bandXform = a_bandXform;
	v_shapeData = a_shapeData;
	v_walk = a_walk;

	slug_emitVertex(a_position.xyz, a_emCoord.xy, a_emCoord.zw, a_effectData.z * a_frame.z, a_effectData.xw, a_frame.xyz, a_effectData.z, uint(a_position.w));
}
