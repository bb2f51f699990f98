#include "osgSlug/ShapeDrawable.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <osg/GLExtensions>
#include <osg/Notify>
#include <osg/PrimitiveSet>

#include "ShaderRecords.hpp"

namespace osgSlug {

namespace {

constexpr unsigned VERTICES_PER_LAYER = 4;

// Corner order of every quad: uv (0,0), (1,0), (1,1), (0,1).
constexpr float CORNER_U[VERTICES_PER_LAYER] = {0, 1, 1, 0};
constexpr float CORNER_V[VERTICES_PER_LAYER] = {0, 0, 1, 1};

} // namespace

ShapeDrawable::ShapeDrawable() {
	setUseDisplayList(false);
	setUseVertexBufferObjects(true);
}

ShapeDrawable::ShapeDrawable(Atlas* atlas, const slughorn::CompositeShape& composite): ShapeDrawable() {
	_atlas = atlas;
	_composite = composite;
}

ShapeDrawable::ShapeDrawable(const ShapeDrawable& other, const osg::CopyOp& copyop):
osg::Geometry(other, copyop),
_atlas(other._atlas),
_composite(other._composite) {
	// A copy is compiled anew: its buffers and StateSet entries must be its own.
}

ShapeDrawable::~ShapeDrawable() = default;

slughorn::CompositeShape ShapeDrawable::compositeFor(const slughorn::Atlas& atlas, const slughorn::Key& key) {
	if(const slughorn::CompositeShape* composite = atlas.getComposite(key)) return *composite;

	const slughorn::Shape* shape = atlas.getShape(key);

	if(!shape) throw std::out_of_range("osgSlug: the atlas has no shape or composite '" + key.str() + "'");

	slughorn::CompositeShape single;
	slughorn::Layer layer;

	layer.key = key;
	single.layers.push_back(layer);
	single.advance = shape->advance;

	return single;
}

void ShapeDrawable::compile() {
	if(!_atlas || !_atlas->isPacked()) throw std::logic_error(std::string(className()) + "::compile: needs an atlas that is built and packed (Atlas::packTextures())");

	const std::size_t layers = _composite.layers.size();

	_shapes.assign(layers, nullptr);
	_records.assign(layers, LayerRecord{});
	_positions = new osg::Vec4Array(unsigned(layers * VERTICES_PER_LAYER));
	_emCoords = new osg::Vec4Array(unsigned(layers * VERTICES_PER_LAYER));

	osg::ref_ptr<osg::DrawElementsUInt> triangles = new osg::DrawElementsUInt(GL_TRIANGLES);

	triangles->reserve(layers * 6);

	for(std::size_t i = 0; i < layers; i++) {
		const slughorn::Layer& layer = _composite.layers[i];

		_shapes[i] = _atlas->getShape(layer.key);

		if(!_shapes[i]) OSG_WARN << className() << "::compile: layer " << i << ": no shape '" << layer.key.str() << "' in the atlas; it draws nothing" << std::endl;

		updateRecord(i);
		writeVertices(i);

		const auto base = GLuint(i * VERTICES_PER_LAYER);

		for(GLuint corner: {0u, 1u, 2u, 0u, 2u, 3u}) triangles->push_back(base + corner);
	}

	setVertexAttribArray(0, _positions.get(), osg::Array::BIND_PER_VERTEX);
	setVertexAttribArray(1, _emCoords.get(), osg::Array::BIND_PER_VERTEX);
	removePrimitiveSet(0, getNumPrimitiveSets());
	addPrimitiveSet(triangles.get());

	osg::StateSet* stateSet = getOrCreateStateSet();

	compilePath(*stateSet);

	const bool effects = std::any_of(_composite.layers.begin(), _composite.layers.end(), [](const slughorn::Layer& l) { return l.effectId != EFFECT_NONE; });

	if(effects) stateSet->setDefine("OSGSLUG_EFFECTS");

	_compiled = true;
	dirtyBound();
}

void ShapeDrawable::updateRecord(std::size_t i) {
	const slughorn::Shape* shape = _shapes[i];

	if(!shape) {
		_records[i] = LayerRecord{};

		return;
	}

	_records[i] = records::layerRecord(*_atlas, _composite.layers[i], *shape);
}

void ShapeDrawable::writeVertices(std::size_t i) {
	const slughorn::Layer& layer = _composite.layers[i];
	const slughorn::Shape* shape = _shapes[i];
	const auto at = unsigned(i * VERTICES_PER_LAYER);
	const auto layerId = float(i + 1);

	// A missing or empty shape gets a degenerate quad: it keeps its place (and index) but
	// covers no pixel.
	if(!shape || shape->empty()) {
		for(unsigned c = 0; c < VERTICES_PER_LAYER; c++) {
			(*_positions)[at + c] = osg::Vec4(layer.transform.x, layer.transform.y, layer.transform.z, layerId);
			(*_emCoords)[at + c] = osg::Vec4(0, 0, CORNER_U[c], CORNER_V[c]);
		}

		return;
	}

	const slughorn::Quad quad = shape->computeQuad(layer.transform, layer.scale, layer.expand);
	// The em box of the quad, grown by the same expand computeQuad used.
	const double e = layer.expand;
	const double emX[2] = {double(shape->bearingX) - e, double(shape->bearingX) + double(shape->width) + e};
	const double emY[2] = {double(shape->bearingY) - double(shape->height) - e, double(shape->bearingY) + e};
	const float worldX[2] = {quad.x0, quad.x1};
	const float worldY[2] = {quad.y0, quad.y1};

	for(unsigned c = 0; c < VERTICES_PER_LAYER; c++) {
		const auto u = std::size_t(CORNER_U[c]);
		const auto v = std::size_t(CORNER_V[c]);
		slughorn::slug_t localX = 0;
		slughorn::slug_t localY = 0;

		shape->toLocal(emX[u], emY[v], localX, localY);
		(*_positions)[at + c] = osg::Vec4(worldX[u], worldY[v], layer.transform.z, layerId);
		(*_emCoords)[at + c] = osg::Vec4(localX, localY, CORNER_U[c], CORNER_V[c]);
	}
}

void ShapeDrawable::requireCompiled(const char* what, std::size_t layer) const {
	if(!_compiled) throw std::logic_error(std::string(className()) + "::" + what + ": call compile() first");

	if(layer >= _composite.layers.size())
		throw std::out_of_range(std::string(className()) + "::" + what + ": layer " + std::to_string(layer) + " of " + std::to_string(_composite.layers.size()));
}

void ShapeDrawable::markDynamic() {
	setDataVariance(osg::Object::DYNAMIC);
}

void ShapeDrawable::setLayerColor(std::size_t layer, const slughorn::Color& color) {
	requireCompiled("setLayerColor", layer);
	_composite.layers[layer].color = color;
	updateRecord(layer);
	writeLayer(layer);
	markDynamic();
}

void ShapeDrawable::setLayerEffectId(std::size_t layer, uint32_t effectId, slughorn::slug_t param) {
	requireCompiled("setLayerEffectId", layer);
	_composite.layers[layer].effectId = effectId;
	_composite.layers[layer].effectParam = param;
	updateRecord(layer);
	writeLayer(layer);

	if(effectId != EFFECT_NONE) getOrCreateStateSet()->setDefine("OSGSLUG_EFFECTS");

	markDynamic();
	dirtyBound();
}

void ShapeDrawable::setLayerEffectId(std::size_t layer, uint32_t effectId) {
	requireCompiled("setLayerEffectId", layer);
	setLayerEffectId(layer, effectId, _composite.layers[layer].effectParam);
}

void ShapeDrawable::setLayerVisible(std::size_t layer, bool visible) {
	requireCompiled("setLayerVisible", layer);
	_composite.layers[layer].visible = visible;
	updateRecord(layer);
	writeLayer(layer);
	markDynamic();
	dirtyBound();
}

void ShapeDrawable::setLayerShape(std::size_t layer, const slughorn::Key& key) {
	requireCompiled("setLayerShape", layer);

	const slughorn::Shape* shape = _atlas->getShape(key);

	if(!shape) throw std::out_of_range(std::string(className()) + "::setLayerShape: no shape '" + key.str() + "' in the atlas");

	_composite.layers[layer].key = key;
	_shapes[layer] = shape;
	updateRecord(layer);
	writeLayer(layer);
	writeVertices(layer);
	_positions->dirty();
	_emCoords->dirty();
	markDynamic();
	dirtyBound();
}

void ShapeDrawable::setLayerShapeIndex(std::size_t layer, uint32_t shapeIndex) {
	requireCompiled("setLayerShapeIndex", layer);

	if(shapeIndex >= _atlas->shapes().size())
		throw std::out_of_range(std::string(className()) + "::setLayerShapeIndex: shape index " + std::to_string(shapeIndex) + " of " + std::to_string(_atlas->shapes().size()));

	setLayerShape(layer, _atlas->shapes()[shapeIndex].key);
}

osg::BoundingBox ShapeDrawable::computeBoundingBox() const {
	osg::BoundingBox box;

	if(!_atlas) return box;

	for(const slughorn::Layer& layer : _composite.layers) {
		const slughorn::Shape* shape = _atlas->getShape(layer.key);

		if(!shape || shape->empty() || !layer.visible) continue;

		const slughorn::Quad q = shape->computeQuad(layer.transform, layer.scale, layer.expand);

		if(layer.effectId == EFFECT_SPIN || layer.effectId == EFFECT_ROTATE) {
			// Any rotation about the layer origin stays within the circle through the farthest corner.
			const double dx = std::max(std::abs(double(q.x0) - layer.transform.x), std::abs(double(q.x1) - layer.transform.x));
			const double dy = std::max(std::abs(double(q.y0) - layer.transform.y), std::abs(double(q.y1) - layer.transform.y));
			const auto r = float(std::hypot(dx, dy));

			box.expandBy(osg::Vec3(layer.transform.x - r, layer.transform.y - r, layer.transform.z));
			box.expandBy(osg::Vec3(layer.transform.x + r, layer.transform.y + r, layer.transform.z));
		}

		else {
			box.expandBy(osg::Vec3(q.x0, q.y0, layer.transform.z));
			box.expandBy(osg::Vec3(q.x1, q.y1, layer.transform.z));
		}
	}

	return box;
}

void ShapeDrawable::drawImplementation(osg::RenderInfo& renderInfo) const {
	osg::State& state = *renderInfo.getState();

	// The shaders read osg_ModelViewProjectionMatrix, which OSG's GL2 build supplies only when
	// asked: the headless context asks, an ordinary window (osgviewer's) does not. Ask from now
	// on, and hand this first draw the matrices it was given before the flag was on.
	if(!state.getUseModelViewAndProjectionUniforms()) {
		state.setUseModelViewAndProjectionUniforms(true);
		state.getModelViewMatrixUniform()->set(state.getModelViewMatrix());
		state.getProjectionMatrixUniform()->set(state.getProjectionMatrix());
		state.updateModelViewAndProjectionMatrixUniforms();
		state.applyModelViewAndProjectionUniformsIfRequired();
	}

	// Dilation works in pixels: hand the shaders the viewport of whichever camera draws now.
	if(const osg::Program::PerContextProgram* program = state.getLastAppliedProgramObject()) {
		const GLint location = program->getUniformLocation(osg::Uniform::getNameID("osgSlug_viewportSize"));
		const osg::Viewport* viewport = state.getCurrentViewport();

		if(location >= 0 && viewport) state.get<osg::GLExtensions>()->glUniform2f(location, float(viewport->width()), float(viewport->height()));
	}

	osg::Geometry::drawImplementation(renderInfo);
}

void ShapeDrawable::accept(osg::PrimitiveFunctor& functor) const {
	if(!_positions || _positions->empty()) return;

	std::vector<osg::Vec3> corners(_positions->size());

	for(std::size_t i = 0; i < corners.size(); i++) {
		const osg::Vec4& p = (*_positions)[i];

		corners[i] = osg::Vec3(p.x(), p.y(), p.z());
	}

	functor.setVertexArray(unsigned(corners.size()), corners.data());

	for(unsigned i = 0; i < getNumPrimitiveSets(); i++) getPrimitiveSet(i)->accept(functor);
}

} // namespace osgSlug
