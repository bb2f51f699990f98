#pragma once

// Where one drawable path keeps a ShapeDrawable's per-layer data, and how that path draws the
// drawable's mesh: the SSBO store (a layer buffer bound beside the atlas' shape buffer) or the
// GL3 store (per-vertex copies drawn through a geometry that shares the drawable's mesh).

#include <cstddef>

#include <osg/Geometry>
#include <osg/RenderInfo>

#include "osgSlug/Atlas.hpp"
#include "osgSlug/LayerRecord.hpp"
#include "ShaderRecords.hpp"

namespace osgSlug {

class LayerStore: public osg::Referenced {
public:
	// Sizes the store for `layers` layers of `mesh` (the drawable's own vertex arrays and
	// triangles, verticesPerLayer vertices per layer) drawn from `atlas`; `gradients`: some layer
	// names a gradient (a store may leave out what only gradients read).
	virtual void resize(Atlas& atlas, const osg::Geometry& mesh, std::size_t layers, std::size_t verticesPerLayer, bool gradients) = 0;

	// Layer `layer`'s record and the record of the shape it draws (all zero: none).
	virtual void write(std::size_t layer, const LayerRecord& record, const records::ShapeRecord& shape) = 0;

	// Marks one layer's data (or all) for upload at the next draw.
	virtual void dirty(std::size_t layer) = 0;
	virtual void dirtyAll() = 0;

	// Draws `mesh` (the drawable) with this store's data on the context of `renderInfo`.
	virtual void draw(osg::RenderInfo& renderInfo, const osg::Geometry& mesh) const = 0;

	virtual void resizeGLObjectBuffers(unsigned int maxSize) = 0;
	virtual void releaseGLObjects(osg::State* state) const = 0;

protected:
	~LayerStore() override = default;
};

class SSBOLayerStore: public LayerStore {
public:
	void resize(Atlas& atlas, const osg::Geometry& mesh, std::size_t layers, std::size_t verticesPerLayer, bool gradients) override;
	void write(std::size_t layer, const LayerRecord& record, const records::ShapeRecord& shape) override;
	void dirty(std::size_t layer) override;
	void dirtyAll() override;
	void draw(osg::RenderInfo& renderInfo, const osg::Geometry& mesh) const override;
	void resizeGLObjectBuffers(unsigned int maxSize) override;
	void releaseGLObjects(osg::State* state) const override;

	const std::vector<osg::ref_ptr<osg::Vec4Array>>& layerData() const { return _layerData; }

private:
	osg::ref_ptr<Atlas> _atlas;
	// One 4-element array per layer (at least one), back to back in _buffer.
	std::vector<osg::ref_ptr<osg::Vec4Array>> _layerData;
	osg::ref_ptr<osg::ShaderStorageBufferObject> _buffer;
};

class GL3LayerStore: public LayerStore {
public:
	void resize(Atlas& atlas, const osg::Geometry& mesh, std::size_t layers, std::size_t verticesPerLayer, bool gradients) override;
	void write(std::size_t layer, const LayerRecord& record, const records::ShapeRecord& shape) override;
	void dirty(std::size_t layer) override;
	void dirtyAll() override;
	void draw(osg::RenderInfo& renderInfo, const osg::Geometry& mesh) const override;
	void resizeGLObjectBuffers(unsigned int maxSize) override;
	void releaseGLObjects(osg::State* state) const override;

private:
	std::size_t _verticesPerLayer = 4;
	// The drawable's arrays and triangles plus the per-vertex copies (locations 2..8, 12, 13); the
	// three gradient arrays (6, 7, 13) only where some layer names a gradient.
	osg::ref_ptr<osg::Geometry> _geometry;
	osg::ref_ptr<osg::Vec4Array> _colors;
	osg::ref_ptr<osg::Vec4Array> _bandXforms;
	osg::ref_ptr<osg::Vec4uiArray> _shapeData;
	osg::ref_ptr<osg::Vec4Array> _effectData;
	osg::ref_ptr<osg::Vec4Array> _gradientMeta;
	osg::ref_ptr<osg::Vec4Array> _gradientXforms;
	osg::ref_ptr<osg::Vec4Array> _gradientModes;
	osg::ref_ptr<osg::Vec4Array> _frames;
	osg::ref_ptr<osg::Vec4Array> _walks;
};

} // namespace osgSlug
