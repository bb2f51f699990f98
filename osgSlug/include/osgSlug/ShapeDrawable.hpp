#pragma once

// The drawables of osgSlug: one quad (a mesh, for the Subdivided drawables) per layer of a
// slughorn::CompositeShape, covered by the Slug fragment shader. Two drawable paths hand the
// per-layer data to the shaders and draw the same pixels: SSBO (GL 4.3, the default) keeps it in
// a shader storage buffer, GL3 (GL 3.3) in vertex attributes. The path is chosen per graphics
// context when a drawable is drawn there (setDrawPath), so one drawable (or Text) runs on every
// context; SSBOShapeDrawable and GL3ShapeDrawable are ShapeDrawables preset to each path.
//
// Effect ids (Layer::effectId, setLayerEffectId):
//   0  plain fill
//   8  EFFECT_SPIN: rigid rotation about the layer origin by simulation time * param rad/s
//   9  EFFECT_ROTATE: rigid rotation about the layer origin by the angle param (radians)
// Other ids draw as 0; user effects hook in by overriding slug_emitVertex (shaders/
// slug_vertex.glsl) through OSGSLUG_SHADER_PATH, where effectId and param arrive unchanged.

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <mutex>
#include <vector>

#include <osg/Geometry>
#include <slughorn/composite_shape.hpp>

#include "Atlas.hpp"
#include "LayerRecord.hpp"

namespace osgSlug {

using Vec3 = osg::Vec3;

// Where the point (u, v) in [0, 1]^2 of a drawable's flat layout goes in object space.
using PositionCallback = std::function<Vec3(slughorn::slug_t u, slughorn::slug_t v)>;

class LayerStore;

namespace records {
struct ShapeRecord;
}

class ShapeDrawable: public osg::Geometry {
public:
	static constexpr uint32_t EFFECT_NONE = 0;
	static constexpr uint32_t EFFECT_SPIN = 8;
	static constexpr uint32_t EFFECT_ROTATE = 9;

	// How the layers reach the shaders on each graphics context.
	enum DrawPath {
		SSBO, // the layer buffer (GL 4.3); a context without GL 4.3 draws through GL3 (one notice per context)
		GL3   // per-vertex copies of every layer's data (GL 3.3), on every context
	};

	// Shader storage binding of the layer buffer (the atlas' shape buffer is Atlas::SHAPE_BUFFER_BINDING).
	static constexpr unsigned int LAYER_BUFFER_BINDING = 1;
	// Vertex attribute location of a color gradient's box (Text's; slug_vertex.glsl): only
	// drawables with one have that array.
	static constexpr unsigned int COLOR_GRADIENT_BOX_ATTRIBUTE = 11;

	explicit ShapeDrawable(DrawPath path = SSBO);
	ShapeDrawable(Atlas* atlas, const slughorn::CompositeShape& composite, DrawPath path = SSBO);
	// A copy of a compiled drawable is compiled into its own buffers and a shallow copy of the
	// original's StateSet.
	ShapeDrawable(const ShapeDrawable& other, const osg::CopyOp& copyop = osg::CopyOp::SHALLOW_COPY);

	META_Object(osgSlug, ShapeDrawable)

	// Takes effect at the next draw on each context (the StateSet's program follows it).
	void setDrawPath(DrawPath path);
	DrawPath getDrawPath() const { return _drawPath; }

	// The atlas must be built; compile() needs it packed.
	void setAtlas(Atlas* atlas) { _atlas = atlas; }
	Atlas* getAtlas() const { return _atlas.get(); }

	// What to draw: the layers of a composite (copied).
	void setComposite(const slughorn::CompositeShape& composite) { _composite = composite; }
	const slughorn::CompositeShape& getComposite() const { return _composite; }

	// What `key` draws: the atlas' composite of that key, else its shape as one white layer at
	// scale 1. Throws std::out_of_range naming the key when the atlas has neither.
	static slughorn::CompositeShape compositeFor(const slughorn::Atlas& atlas, const slughorn::Key& key);

	// Builds the vertices and per-layer data and writes the program (and, for the SSBO path,
	// the layer buffer binding) into this drawable's StateSet; merge the atlas'
	// createDefaultStateSet() into it (or a parent's). Layers whose key the atlas lacks are
	// reported through osg::notify and drawn as nothing. Throws std::logic_error without a
	// packed atlas and std::out_of_range for a gradient id the atlas lacks.
	void compile();
	bool isCompiled() const { return _compiled; }

	std::size_t getNumLayers() const { return _composite.layers.size(); }

	// Runtime changes of one layer (0-based); each throws std::logic_error before compile() and
	// std::out_of_range for a bad index. The change reaches the GPU after dirtyLayers().
	void setLayerColor(std::size_t layer, const slughorn::Color& color);
	void setLayerEffectId(std::size_t layer, uint32_t effectId, slughorn::slug_t param);
	void setLayerEffectId(std::size_t layer, uint32_t effectId);
	void setLayerVisible(std::size_t layer, bool visible);
	// Draws another shape of the atlas in this layer's place (glyph-swap cycling: load the
	// glyphs with LoadConfig::uniform so they share one box). Rewrites the layer's vertices.
	void setLayerShape(std::size_t layer, const slughorn::Key& key);
	void setLayerShapeIndex(std::size_t layer, uint32_t shapeIndex);

	// Uploads the changes of one layer (the SSBO path re-uploads only its 80 bytes), or of all layers.
	void dirtyLayers(std::size_t layer);
	void dirtyLayers();

	// The SSBO path's layer buffer: one 4-element array (a LayerRecord) per layer, all in one
	// shader storage buffer object, so that dirtying one re-uploads only that layer's range.
	// Empty before compile(), and for a GL3 drawable until some context draws it through SSBO.
	const std::vector<osg::ref_ptr<osg::Vec4Array>>& getLayerBuffer() const;

	// The layer a primitive (triangle) index of accept(PrimitiveFunctor) belongs to, e.g. from
	// osgUtil::LineSegmentIntersector::Intersection::primitiveIndex.
	std::size_t layerOfPrimitive(unsigned int primitiveIndex) const { return primitiveIndex / (2 * _stepsU * _stepsV); }

	// Vertices of each layer's mesh: (stepsU + 1) x (stepsV + 1); 4 for a flat drawable.
	std::size_t verticesPerLayer() const { return std::size_t(_stepsU + 1) * (_stepsV + 1); }

	osg::BoundingBox computeBoundingBox() const override;
	// Draws through the path that getDrawPath() gives on this context; nothing before compile().
	void drawImplementation(osg::RenderInfo& renderInfo) const override;
	// Triangles of every layer's quad or mesh in object space, for picking and intersection.
	void accept(osg::PrimitiveFunctor& functor) const override;
	using osg::Geometry::accept;

	void resizeGLObjectBuffers(unsigned int maxSize) override;
	void releaseGLObjects(osg::State* state = nullptr) const override;

protected:
	~ShapeDrawable() override;

	// setLayerShape() without updating the shader features, for changes of many layers at once
	// (Text::setText): call updateFeatures() after the last.
	void replaceLayerShape(std::size_t layer, const slughorn::Key& key);
	// Sets the StateSet's feature #defines from the layers as they are now (ShaderFeatures.hpp);
	// it reads every layer.
	void updateFeatures();

	// Text's color gradients: layer i's color times the bilinear interpolation of `corners` (top
	// left, bottom left, bottom right, top right: osgText's order; straight RGBA) over boxes[i]
	// ((x0, y0, x1, y1) in the flat layout; x1 < x0: no gradient on that layer), computed per
	// pixel. Empty `boxes`: no gradient, and the shaders compile without OSGSLUG_COLOR_GRADIENT.
	// Before compile() it is what compile() builds. After it, it takes effect at once and returns
	// true when there is one box per layer and whether there is a gradient is unchanged; otherwise
	// it returns false and takes effect at the next compile().
	bool setColorGradient(std::vector<osg::Vec4> boxes, const std::array<osg::Vec4, 4>& corners);

	// Vertex attribute locations of a displaced mesh's tangents (object units per local unit).
	static constexpr unsigned int TANGENT_X_ATTRIBUTE = 9;
	static constexpr unsigned int TANGENT_Y_ATTRIBUTE = 10;

	// a_position (xyz, w = 1-based layer) and a_emCoord (xy shape-local, zw mesh uv), and for
	// a displaced mesh a_tangentX / a_tangentY: verticesPerLayer() per layer.
	osg::ref_ptr<osg::Vec4Array> _positions;
	osg::ref_ptr<osg::Vec4Array> _emCoords;
	osg::ref_ptr<osg::Vec3Array> _tangentsX;
	osg::ref_ptr<osg::Vec3Array> _tangentsY;

	// The subdivided drawables' mesh: cells per layer and the displacement (none = flat).
	unsigned int _stepsU = 1;
	unsigned int _stepsV = 1;
	PositionCallback _positionCallback;

	void requireCompiled(const char* what, std::size_t layer) const;
	void markDynamic();
	// Whether some layer of `composite` names a gradient: compile() sizes the GL3 path's
	// per-vertex data by it, so a layer changed in place (without compile()) must not change it.
	static bool namesGradient(const slughorn::CompositeShape& composite);

	osg::ref_ptr<Atlas> _atlas;
	slughorn::CompositeShape _composite;

private:
	// The layers' flat object-space box, which the position callback's (u, v) spans.
	osg::BoundingBoxd flatBounds() const;
	osg::Vec3d displace(double x, double y, double z) const;
	void writeVertices(std::size_t layer);
	// Writes the color gradient's box attribute and corner uniform.
	void writeColorGradient();
	// The shape layer `i` draws, or null.
	const slughorn::Shape* shapeOf(std::size_t layer) const;
	// Takes layer `i`'s shape (by its key) and shape record from the atlas.
	void takeShape(std::size_t layer);
	// Layer `i`'s record as its layer and shape stand now.
	LayerRecord recordOf(std::size_t layer) const;
	// Recomputes layer `i`'s record and writes it into every store.
	void updateRecord(std::size_t layer);
	// The store of `path`, made (and filled from the records) on first use.
	LayerStore& store(DrawPath path) const;
	void fill(LayerStore& store) const;

	// What layer i draws: its shape's index in the atlas (shaders::NO_SHAPE: none) and shader
	// record, taken when the layer is set, so that a draw thread filling a store late reads
	// nothing of the atlas, which may be growing meanwhile.
	std::vector<uint32_t> _shapeIndices;
	std::vector<records::ShapeRecord> _shapeRecords;
	std::vector<LayerRecord> _records;
	osg::BoundingBoxd _flatBox;
	std::vector<osg::Vec4> _colorGradientBoxes;
	std::array<osg::Vec4, 4> _colorGradientCorners;
	osg::ref_ptr<osg::Vec4Array> _colorGradientBoxArray;
	bool _compiled = false;
	DrawPath _drawPath = SSBO;
	// One per path that some context draws this drawable through (index = DrawPath); draw
	// threads of several contexts may make one at once.
	mutable osg::ref_ptr<LayerStore> _stores[2];
	mutable std::mutex _storesMutex;
};

} // namespace osgSlug
