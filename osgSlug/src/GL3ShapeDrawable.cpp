#include "osgSlug/GL3ShapeDrawable.hpp"

#include "ShaderLibrary.hpp"
#include "ShaderRecords.hpp"

namespace osgSlug {

namespace {

template<class ArrayT>
osg::ref_ptr<ArrayT> perVertex(std::size_t vertices) {
	return new ArrayT(unsigned(vertices));
}

} // namespace

void GL3ShapeDrawable::compilePath(osg::StateSet& stateSet) {
	const std::size_t layers = getNumLayers();
	const std::size_t vertices = layers * verticesPerLayer();

	_colors = perVertex<osg::Vec4Array>(vertices);
	_bandXforms = perVertex<osg::Vec4Array>(vertices);
	_shapeData = perVertex<osg::Vec4uiArray>(vertices);
	_effectData = perVertex<osg::Vec4Array>(vertices);
	_gradientMeta = perVertex<osg::Vec4Array>(vertices);
	_gradientXforms = perVertex<osg::Vec4Array>(vertices);
	_frames = perVertex<osg::Vec4Array>(vertices);
	// Integer attribute: glVertexAttribIPointer, not converted to float.
	_shapeData->setPreserveDataType(true);

	for(std::size_t i = 0; i < layers; i++) writeLayer(i);

	setVertexAttribArray(2, _colors.get(), osg::Array::BIND_PER_VERTEX);
	setVertexAttribArray(3, _bandXforms.get(), osg::Array::BIND_PER_VERTEX);
	setVertexAttribArray(4, _shapeData.get(), osg::Array::BIND_PER_VERTEX);
	setVertexAttribArray(5, _effectData.get(), osg::Array::BIND_PER_VERTEX);
	setVertexAttribArray(6, _gradientMeta.get(), osg::Array::BIND_PER_VERTEX);
	setVertexAttribArray(7, _gradientXforms.get(), osg::Array::BIND_PER_VERTEX);
	setVertexAttribArray(8, _frames.get(), osg::Array::BIND_PER_VERTEX);
	stateSet.setAttribute(shaders::program(shaders::Path::GL3));
}

void GL3ShapeDrawable::writeLayer(std::size_t layer) {
	const LayerRecord& r = layerRecord(layer);
	const slughorn::Shape* shape = layerShape(layer);
	const records::ShapeRecord s = shape ? records::shapeRecord(*shape, _atlas->getBandTextureData()) : records::ShapeRecord{};
	const osg::Vec4 effect(r.effectData.x(), 0.0f, r.effectData.z(), r.effectData.w());

	const std::size_t perLayer = verticesPerLayer();

	for(std::size_t c = 0; c < perLayer; c++) {
		const auto at = unsigned(layer * perLayer + c);

		(*_colors)[at] = r.color;
		(*_bandXforms)[at] = s.bandXform;
		(*_shapeData)[at] = s.data;
		(*_effectData)[at] = effect;
		(*_gradientMeta)[at] = r.gradientMeta;
		(*_gradientXforms)[at] = r.gradientXform;
		(*_frames)[at] = s.frame;
	}
}

void GL3ShapeDrawable::dirtyLayers(std::size_t layer) {
	requireCompiled("dirtyLayers", layer);
	dirtyLayers();
}

void GL3ShapeDrawable::dirtyLayers() {
	for(osg::Array* array : {static_cast<osg::Array*>(_colors.get()), static_cast<osg::Array*>(_bandXforms.get()), static_cast<osg::Array*>(_shapeData.get()),
		    static_cast<osg::Array*>(_effectData.get()), static_cast<osg::Array*>(_gradientMeta.get()), static_cast<osg::Array*>(_gradientXforms.get()),
		    static_cast<osg::Array*>(_frames.get())}) {
		if(array) array->dirty();
	}
}

} // namespace osgSlug
