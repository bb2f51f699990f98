#include "LayerStore.hpp"
#include "ShaderRecords.hpp"

namespace osgSlug {

namespace {

// Vertex attribute locations of slug_gl3.vert.glsl; 0, 1 and the tangents are the drawable's.
enum Attribute : unsigned int { COLOR = 2, BAND_XFORM, SHAPE_DATA, EFFECT_DATA, GRADIENT_META, GRADIENT_XFORM, FRAME, WALK = 12, GRADIENT_MODE };

// The drawable's own arrays (ShapeDrawable.hpp: positions, em coordinates, tangents, the color
// gradient's box), which this store's geometry draws too.
constexpr unsigned int SHARED_ATTRIBUTES[] = {0, 1, 9, 10, 11};

} // namespace

void GL3LayerStore::resize(Atlas&, const osg::Geometry& mesh, std::size_t layers, std::size_t verticesPerLayer, bool gradients) {
	const auto vertices = unsigned(layers * verticesPerLayer);

	_verticesPerLayer = verticesPerLayer;
	_geometry = new osg::Geometry;
	_geometry->setName("osgSlug GL3 path");
	_geometry->setUseDisplayList(false);
	_geometry->setUseVertexBufferObjects(true);

	for(unsigned int location : SHARED_ATTRIBUTES) {
		if(osg::Array* array = const_cast<osg::Array*>(mesh.getVertexAttribArray(location))) _geometry->setVertexAttribArray(location, array, osg::Array::BIND_PER_VERTEX);
	}

	for(unsigned int i = 0; i < mesh.getNumPrimitiveSets(); i++) _geometry->addPrimitiveSet(const_cast<osg::PrimitiveSet*>(mesh.getPrimitiveSet(i)));

	_colors = new osg::Vec4Array(vertices);
	_bandXforms = new osg::Vec4Array(vertices);
	_shapeData = new osg::Vec4uiArray(vertices);
	_effectData = new osg::Vec4Array(vertices);
	// 48 bytes a vertex that only gradient variants read (OSGSLUG_GRADIENTS): a drawable whose
	// layers name none (ShapeDrawable::namesGradient at compile()) neither stores nor uploads
	// them, and its shader reads no such attribute.
	_gradientMeta = gradients ? new osg::Vec4Array(vertices) : nullptr;
	_gradientXforms = gradients ? new osg::Vec4Array(vertices) : nullptr;
	_gradientModes = gradients ? new osg::Vec4Array(vertices) : nullptr;
	_frames = new osg::Vec4Array(vertices);
	_walks = new osg::Vec4Array(vertices);
	// Integer attribute: glVertexAttribIPointer, not converted to float.
	_shapeData->setPreserveDataType(true);

	_geometry->setVertexAttribArray(COLOR, _colors.get(), osg::Array::BIND_PER_VERTEX);
	_geometry->setVertexAttribArray(BAND_XFORM, _bandXforms.get(), osg::Array::BIND_PER_VERTEX);
	_geometry->setVertexAttribArray(SHAPE_DATA, _shapeData.get(), osg::Array::BIND_PER_VERTEX);
	_geometry->setVertexAttribArray(EFFECT_DATA, _effectData.get(), osg::Array::BIND_PER_VERTEX);
	if(gradients) {
		_geometry->setVertexAttribArray(GRADIENT_META, _gradientMeta.get(), osg::Array::BIND_PER_VERTEX);
		_geometry->setVertexAttribArray(GRADIENT_XFORM, _gradientXforms.get(), osg::Array::BIND_PER_VERTEX);
		_geometry->setVertexAttribArray(GRADIENT_MODE, _gradientModes.get(), osg::Array::BIND_PER_VERTEX);
	}

	_geometry->setVertexAttribArray(FRAME, _frames.get(), osg::Array::BIND_PER_VERTEX);
	_geometry->setVertexAttribArray(WALK, _walks.get(), osg::Array::BIND_PER_VERTEX);
	// Layers change at run time (dirtyLayers() uploads their vertices' records in place).
	_colors->getBufferObject()->setUsage(GL_DYNAMIC_DRAW);
}

void GL3LayerStore::write(std::size_t layer, const LayerRecord& record, const records::ShapeRecord& s) {
	// No shape index: the shape's record travels with the vertices.
	const osg::Vec4 effect(record.effectData.x(), 0.0f, record.effectData.z(), record.effectData.w());

	for(std::size_t c = 0; c < _verticesPerLayer; c++) {
		const auto at = unsigned(layer * _verticesPerLayer + c);

		(*_colors)[at] = record.color;
		(*_bandXforms)[at] = s.bandXform;
		(*_shapeData)[at] = s.data;
		(*_effectData)[at] = effect;
		(*_frames)[at] = s.frame;
		(*_walks)[at] = s.walk;

		if(_gradientMeta) {
			(*_gradientMeta)[at] = record.gradientMeta;
			(*_gradientXforms)[at] = record.gradientXform;
			(*_gradientModes)[at] = record.gradientMode;
		}
	}
}

void GL3LayerStore::dirty(std::size_t) {
	// The arrays upload whole.
	dirtyAll();
}

void GL3LayerStore::dirtyAll() {
	for(osg::Array* array : {static_cast<osg::Array*>(_colors.get()), static_cast<osg::Array*>(_bandXforms.get()), static_cast<osg::Array*>(_shapeData.get()),
		    static_cast<osg::Array*>(_effectData.get()), static_cast<osg::Array*>(_gradientMeta.get()), static_cast<osg::Array*>(_gradientXforms.get()),
		    static_cast<osg::Array*>(_gradientModes.get()), static_cast<osg::Array*>(_frames.get()), static_cast<osg::Array*>(_walks.get())})
		if(array) array->dirty();
}

void GL3LayerStore::draw(osg::RenderInfo& renderInfo, const osg::Geometry&) const {
	_geometry->draw(renderInfo);
}

void GL3LayerStore::resizeGLObjectBuffers(unsigned int maxSize) {
	if(_geometry) _geometry->resizeGLObjectBuffers(maxSize);
}

void GL3LayerStore::releaseGLObjects(osg::State* state) const {
	if(_geometry) _geometry->releaseGLObjects(state);
}

} // namespace osgSlug
