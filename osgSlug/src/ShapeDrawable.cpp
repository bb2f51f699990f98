#include "osgSlug/ShapeDrawable.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <osg/GLExtensions>
#include <osg/Notify>
#include <osg/PrimitiveSet>

#include "ContextPath.hpp"
#include "LayerStore.hpp"
#include "ShaderFeatures.hpp"
#include "ShaderLibrary.hpp"
#include "ShaderRecords.hpp"

namespace osgSlug {

namespace {

// The step, in normalized mesh coordinates, of the central differences that give a displaced
// mesh's tangents.
constexpr double TANGENT_STEP = 1e-4;

osg::ref_ptr<LayerStore> makeStore(ShapeDrawable::DrawPath path) {
	if(path == ShapeDrawable::SSBO) return new SSBOLayerStore;

	return new GL3LayerStore;
}

} // namespace

ShapeDrawable::ShapeDrawable(DrawPath path): _drawPath(path) {
	setUseDisplayList(false);
	setUseVertexBufferObjects(true);
}

ShapeDrawable::ShapeDrawable(Atlas* atlas, const slughorn::CompositeShape& composite, DrawPath path): ShapeDrawable(path) {
	_atlas = atlas;
	_composite = composite;
}

ShapeDrawable::ShapeDrawable(const ShapeDrawable& other, const osg::CopyOp& copyop):
osg::Geometry(other, copyop),
_stepsU(other._stepsU),
_stepsV(other._stepsV),
_positionCallback(other._positionCallback),
_atlas(other._atlas),
_composite(other._composite),
_colorGradientBoxes(other._colorGradientBoxes),
_colorGradientCorners(other._colorGradientCorners),
_drawPath(other._drawPath) {
	if(!other._compiled) return;

	// Its own StateSet (sharing the attributes) and buffers: compiling must not touch the original's.
	if(other.getStateSet()) setStateSet(new osg::StateSet(*other.getStateSet(), osg::CopyOp::SHALLOW_COPY));

	compile();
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

	_shapeIndices.assign(layers, shaders::NO_SHAPE);
	_shapeRecords.assign(layers, records::ShapeRecord{});
	_records.assign(layers, LayerRecord{});
	const std::size_t perLayer = verticesPerLayer();

	_positions = new osg::Vec4Array(unsigned(layers * perLayer));
	_emCoords = new osg::Vec4Array(unsigned(layers * perLayer));
	_tangentsX = _positionCallback ? new osg::Vec3Array(unsigned(layers * perLayer)) : nullptr;
	_tangentsY = _positionCallback ? new osg::Vec3Array(unsigned(layers * perLayer)) : nullptr;
	_flatBox = flatBounds();

	osg::ref_ptr<osg::DrawElementsUInt> triangles = new osg::DrawElementsUInt(GL_TRIANGLES);

	triangles->reserve(layers * _stepsU * _stepsV * 6);

	for(std::size_t i = 0; i < layers; i++) {
		const slughorn::Layer& layer = _composite.layers[i];

		takeShape(i);

		if(_shapeIndices[i] == shaders::NO_SHAPE) OSG_WARN << className() << "::compile: layer " << i << ": no shape '" << layer.key.str() << "' in the atlas; it draws nothing" << std::endl;

		_records[i] = recordOf(i);
		writeVertices(i);

		// Row-major grid of (stepsU + 1) x (stepsV + 1) vertices; two triangles per cell.
		const auto base = GLuint(i * perLayer);
		const GLuint row = _stepsU + 1;

		for(GLuint v = 0; v < _stepsV; v++) {
			for(GLuint u = 0; u < _stepsU; u++) {
				const GLuint a = base + v * row + u;

				for(GLuint corner: {a, a + 1, a + row + 1, a, a + row + 1, a + row}) triangles->push_back(corner);
			}
		}
	}

	setVertexAttribArray(0, _positions.get(), osg::Array::BIND_PER_VERTEX);
	setVertexAttribArray(1, _emCoords.get(), osg::Array::BIND_PER_VERTEX);

	if(_positionCallback) {
		setVertexAttribArray(TANGENT_X_ATTRIBUTE, _tangentsX.get(), osg::Array::BIND_PER_VERTEX);
		setVertexAttribArray(TANGENT_Y_ATTRIBUTE, _tangentsY.get(), osg::Array::BIND_PER_VERTEX);
	}

	// Only drawables with a color gradient carry its box per vertex.
	_colorGradientBoxArray = _colorGradientBoxes.size() == layers && layers > 0 ? new osg::Vec4Array(unsigned(layers * perLayer)) : nullptr;

	if(_colorGradientBoxArray || getVertexAttribArray(COLOR_GRADIENT_BOX_ATTRIBUTE))
		setVertexAttribArray(COLOR_GRADIENT_BOX_ATTRIBUTE, _colorGradientBoxArray.get(), osg::Array::BIND_PER_VERTEX);
	writeColorGradient();
	removePrimitiveSet(0, getNumPrimitiveSets());
	addPrimitiveSet(triangles.get());

	{
		// Stores of paths that contexts drew this drawable through are refilled; the preferred
		// path's store is made now, the other on the first context that needs it.
		std::lock_guard<std::mutex> lock(_storesMutex);

		if(!_stores[_drawPath]) _stores[_drawPath] = makeStore(_drawPath);

		for(const osg::ref_ptr<LayerStore>& s : _stores) {
			if(s) fill(*s);
		}
	}

	getOrCreateStateSet()->setAttribute(shaders::program(_drawPath));
	updateFeatures();

	_compiled = true;
	dirtyBound();
}

void ShapeDrawable::updateFeatures() {
	osg::StateSet& stateSet = *getOrCreateStateSet();

	// A variant that changes after compile() changes the StateSet while frames are drawn.
	if(shaders::applyFeatures(stateSet, shaders::featuresOf(_composite, *_atlas, _shapeIndices, bool(_positionCallback), _colorGradientBoxArray.valid())) && _compiled)
		stateSet.setDataVariance(osg::Object::DYNAMIC);
}

bool ShapeDrawable::setColorGradient(std::vector<osg::Vec4> boxes, const std::array<osg::Vec4, 4>& corners) {
	const bool unchanged = boxes == _colorGradientBoxes && corners == _colorGradientCorners;

	_colorGradientBoxes = std::move(boxes);
	_colorGradientCorners = corners;

	if(!_compiled) return true;

	const bool fits = _colorGradientBoxes.size() == _composite.layers.size() && !_composite.layers.empty();

	if(fits != _colorGradientBoxArray.valid()) return false;
	if(unchanged) return true;

	writeColorGradient();
	// The corners are a uniform of the StateSet, the boxes an array frames may be drawing.
	getOrCreateStateSet()->setDataVariance(osg::Object::DYNAMIC);
	markDynamic();

	return true;
}

void ShapeDrawable::writeColorGradient() {
	if(!_colorGradientBoxArray) {
		if(getStateSet()) getStateSet()->removeUniform("osgSlug_colorGradientCorners");

		return;
	}

	const std::size_t perLayer = verticesPerLayer();

	for(std::size_t i = 0; i < _colorGradientBoxes.size(); i++) {
		for(std::size_t c = 0; c < perLayer; c++) (*_colorGradientBoxArray)[unsigned(i * perLayer + c)] = _colorGradientBoxes[i];
	}

	_colorGradientBoxArray->dirty();

	osg::Uniform* uniform = getOrCreateStateSet()->getOrCreateUniform("osgSlug_colorGradientCorners", osg::Uniform::FLOAT_VEC4, 4);

	for(unsigned int i = 0; i < 4; i++) uniform->setElement(i, _colorGradientCorners[i]);
}

const slughorn::Shape* ShapeDrawable::shapeOf(std::size_t i) const {
	return _shapeIndices[i] == shaders::NO_SHAPE ? nullptr : &_atlas->shapes()[_shapeIndices[i]];
}

void ShapeDrawable::takeShape(std::size_t i) {
	const slughorn::Shape* shape = _atlas->getShape(_composite.layers[i].key);

	// A shape added since the atlas was last packed has no place on the GPU yet.
	if(!shape || !_atlas->packedShapeRecord(shape->index, _shapeRecords[i])) {
		_shapeIndices[i] = shaders::NO_SHAPE;
		_shapeRecords[i] = records::ShapeRecord{};
		return;
	}

	_shapeIndices[i] = shape->index;
}

LayerRecord ShapeDrawable::recordOf(std::size_t i) const {
	const slughorn::Shape* shape = shapeOf(i);

	return shape ? records::layerRecord(*_atlas, _composite.layers[i], *shape) : LayerRecord{};
}

void ShapeDrawable::updateRecord(std::size_t i) {
	const LayerRecord record = recordOf(i);
	std::lock_guard<std::mutex> lock(_storesMutex);

	_records[i] = record;

	for(const osg::ref_ptr<LayerStore>& s : _stores) {
		if(s) s->write(i, _records[i], _shapeRecords[i]);
	}
}

bool ShapeDrawable::namesGradient(const slughorn::CompositeShape& composite) {
	return std::any_of(composite.layers.begin(), composite.layers.end(), [](const slughorn::Layer& l) { return l.gradientId != 0; });
}

void ShapeDrawable::fill(LayerStore& store) const {
	store.resize(*_atlas, *this, _records.size(), verticesPerLayer(), namesGradient(_composite));

	for(std::size_t i = 0; i < _records.size(); i++) store.write(i, _records[i], _shapeRecords[i]);
}

LayerStore& ShapeDrawable::store(DrawPath path) const {
	std::lock_guard<std::mutex> lock(_storesMutex);
	osg::ref_ptr<LayerStore>& slot = _stores[path];

	if(!slot) {
		slot = makeStore(path);
		fill(*slot);
	}

	return *slot;
}

void ShapeDrawable::setDrawPath(DrawPath path) {
	_drawPath = path;

	if(_compiled) getOrCreateStateSet()->setAttribute(shaders::program(path));
}

void ShapeDrawable::dirtyLayers(std::size_t layer) {
	requireCompiled("dirtyLayers", layer);

	std::lock_guard<std::mutex> lock(_storesMutex);

	for(const osg::ref_ptr<LayerStore>& s : _stores) {
		if(s) s->dirty(layer);
	}
}

void ShapeDrawable::dirtyLayers() {
	std::lock_guard<std::mutex> lock(_storesMutex);

	for(const osg::ref_ptr<LayerStore>& s : _stores) {
		if(s) s->dirtyAll();
	}
}

const std::vector<osg::ref_ptr<osg::Vec4Array>>& ShapeDrawable::getLayerBuffer() const {
	static const std::vector<osg::ref_ptr<osg::Vec4Array>> none;
	std::lock_guard<std::mutex> lock(_storesMutex);

	return _stores[SSBO] ? static_cast<const SSBOLayerStore&>(*_stores[SSBO]).layerData() : none;
}

osg::BoundingBoxd ShapeDrawable::flatBounds() const {
	osg::BoundingBoxd box;

	for(const slughorn::Layer& layer : _composite.layers) {
		const slughorn::Shape* shape = _atlas->getShape(layer.key);

		if(!shape || shape->empty()) continue;

		const slughorn::Quad q = shape->computeQuad(layer.transform, layer.scale, layer.expand);

		box.expandBy(osg::Vec3d(q.x0, q.y0, layer.transform.z));
		box.expandBy(osg::Vec3d(q.x1, q.y1, layer.transform.z));
	}

	return box;
}

osg::Vec3d ShapeDrawable::displace(double x, double y, double z) const {
	if(!_positionCallback) return {x, y, z};

	const double width = std::max(_flatBox.xMax() - _flatBox.xMin(), 1e-30);
	const double height = std::max(_flatBox.yMax() - _flatBox.yMin(), 1e-30);

	return osg::Vec3d(_positionCallback(slughorn::cv((x - _flatBox.xMin()) / width), slughorn::cv((y - _flatBox.yMin()) / height)));
}

void ShapeDrawable::writeVertices(std::size_t i) {
	const slughorn::Layer& layer = _composite.layers[i];
	const slughorn::Shape* shape = shapeOf(i);
	const std::size_t perLayer = verticesPerLayer();
	const auto at = unsigned(i * perLayer);
	const auto layerId = float(i + 1);

	// A missing or empty shape gets a degenerate mesh: it keeps its place (and index) but
	// covers no pixel.
	if(!shape || shape->empty()) {
		const osg::Vec3d p = displace(layer.transform.x, layer.transform.y, layer.transform.z);

		for(unsigned c = 0; c < perLayer; c++) {
			(*_positions)[at + c] = osg::Vec4(osg::Vec3(p), layerId);
			(*_emCoords)[at + c] = osg::Vec4(0, 0, 0, 0);

			if(_tangentsX) (*_tangentsX)[at + c] = (*_tangentsY)[at + c] = osg::Vec3(0, 0, 0);
		}

		return;
	}

	// The em box of the quad, grown by the same expand computeQuad uses, and its flat
	// object-space box (computed in double as computeQuad does).
	const double e = layer.expand;
	const double s = layer.scale;
	const double emX0 = double(shape->bearingX) - e;
	const double emY0 = double(shape->bearingY) - double(shape->height) - e;
	const double emX1 = double(shape->bearingX) + double(shape->width) + e;
	const double emY1 = double(shape->bearingY) + e;
	// Object units per shape-local unit of the flat layout.
	const double worldPerLocal = s * double(shape->frameSize);
	const double stepX = TANGENT_STEP * (_flatBox.xMax() - _flatBox.xMin());
	const double stepY = TANGENT_STEP * (_flatBox.yMax() - _flatBox.yMin());

	for(unsigned v = 0; v <= _stepsV; v++) {
		for(unsigned u = 0; u <= _stepsU; u++) {
			const unsigned c = at + v * (_stepsU + 1) + u;
			const double fu = double(u) / _stepsU;
			const double fv = double(v) / _stepsV;
			const double emX = emX0 + (emX1 - emX0) * fu;
			const double emY = emY0 + (emY1 - emY0) * fv;
			const double x = double(layer.transform.x) + emX * s;
			const double y = double(layer.transform.y) + emY * s;
			slughorn::slug_t localX = 0;
			slughorn::slug_t localY = 0;

			shape->toLocal(emX, emY, localX, localY);
			(*_positions)[c] = osg::Vec4(osg::Vec3(displace(x, y, layer.transform.z)), layerId);
			(*_emCoords)[c] = osg::Vec4(localX, localY, slughorn::cv(fu), slughorn::cv(fv));

			// Object units per local unit along each local axis, through the displacement.
			if(_tangentsX) {
				const double z = layer.transform.z;

				(*_tangentsX)[c] = osg::Vec3((displace(x + stepX, y, z) - displace(x - stepX, y, z)) * (worldPerLocal / (2 * stepX)));
				(*_tangentsY)[c] = osg::Vec3((displace(x, y + stepY, z) - displace(x, y - stepY, z)) * (worldPerLocal / (2 * stepY)));
			}
		}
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
	markDynamic();
}

void ShapeDrawable::setLayerEffectId(std::size_t layer, uint32_t effectId, slughorn::slug_t param) {
	requireCompiled("setLayerEffectId", layer);
	_composite.layers[layer].effectId = effectId;
	_composite.layers[layer].effectParam = param;
	updateRecord(layer);

	updateFeatures();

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
	markDynamic();
	dirtyBound();
}

void ShapeDrawable::setLayerShape(std::size_t layer, const slughorn::Key& key) {
	replaceLayerShape(layer, key);
	updateFeatures();
}

void ShapeDrawable::replaceLayerShape(std::size_t layer, const slughorn::Key& key) {
	requireCompiled("setLayerShape", layer);

	if(!_atlas->getShape(key)) throw std::out_of_range(std::string(className()) + "::setLayerShape: no shape '" + key.str() + "' in the atlas");

	_composite.layers[layer].key = key;
	takeShape(layer);
	updateRecord(layer);
	writeVertices(layer);
	_positions->dirty();
	_emCoords->dirty();

	if(_tangentsX) {
		_tangentsX->dirty();
		_tangentsY->dirty();
	}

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

	// A displaced mesh is bounded by its vertices (its cells are small by construction).
	if(_positionCallback && _positions) {
		for(std::size_t i = 0; i < _positions->size(); i++) {
			if(_records[i / verticesPerLayer()].effectData.z() != 0.0f) {
				const osg::Vec4& p = (*_positions)[i];

				box.expandBy(osg::Vec3(p.x(), p.y(), p.z()));
			}
		}

		return box;
	}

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
	// Nothing to draw before compile() (no atlas may be set yet).
	if(!_compiled) return;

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
		// The name's id once: getNameID(name) looks the string up in a locked global map.
		static const unsigned int viewportSizeId = osg::Uniform::getNameID("osgSlug_viewportSize");
		const GLint location = program->getUniformLocation(viewportSizeId);
		const osg::Viewport* viewport = state.getCurrentViewport();

		if(location >= 0 && viewport) state.get<osg::GLExtensions>()->glUniform2f(location, float(viewport->width()), float(viewport->height()));
	}

	store(drawPathOn(state, _drawPath)).draw(renderInfo, *this);
}

void ShapeDrawable::resizeGLObjectBuffers(unsigned int maxSize) {
	osg::Geometry::resizeGLObjectBuffers(maxSize);

	std::lock_guard<std::mutex> lock(_storesMutex);

	for(const osg::ref_ptr<LayerStore>& s : _stores) {
		if(s) s->resizeGLObjectBuffers(maxSize);
	}
}

void ShapeDrawable::releaseGLObjects(osg::State* state) const {
	osg::Geometry::releaseGLObjects(state);

	std::lock_guard<std::mutex> lock(_storesMutex);

	for(const osg::ref_ptr<LayerStore>& s : _stores) {
		if(s) s->releaseGLObjects(state);
	}
}

void ShapeDrawable::accept(osg::PrimitiveFunctor& functor) const {
	if(!_positions || _positions->empty()) return;

	std::vector<osg::Vec3> corners(_positions->size());

	for(std::size_t i = 0; i < corners.size(); i++) {
		// A hidden layer's corners collapse onto one point: its triangles keep their indices
		// (primitive index / 2 = layer) but nothing can hit them.
		const std::size_t layer = i / verticesPerLayer();
		const bool hidden = layer < _records.size() && _records[layer].effectData.z() == 0.0f;
		const osg::Vec4& p = (*_positions)[hidden ? layer * verticesPerLayer() : i];

		corners[i] = osg::Vec3(p.x(), p.y(), p.z());
	}

	functor.setVertexArray(unsigned(corners.size()), corners.data());

	for(unsigned i = 0; i < getNumPrimitiveSets(); i++) getPrimitiveSet(i)->accept(functor);
}

} // namespace osgSlug
