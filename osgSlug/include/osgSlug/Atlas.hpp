#pragma once

// A slughorn::Atlas that also owns its GPU side: the curve, band and gradient textures and the
// shape buffer every drawable of the atlas reads, and the StateSet they share. It grows while it
// is drawn: add shapes (Font does, for the glyphs a Text needs) and call packTextures() again;
// each graphics context then uploads only the rows and records that were appended.

#include <atomic>
#include <cstdint>
#include <mutex>
#include <vector>

#include <osg/CopyOp>
#include <osg/Object>
#include <osg/State>
#include <osg/StateSet>
#include <osg/Texture2D>
#include <slughorn/atlas.hpp>

namespace osgSlug {

class AtlasShapeBuffer;
class AtlasTexture;
class ShapeDrawable;

namespace records {
struct ShapeRecord;
}

class Atlas: public osg::Object, public slughorn::Atlas {
public:
	// Texture units of the atlas textures.
	static constexpr unsigned int CURVE_TEXTURE_UNIT = 0;
	static constexpr unsigned int BAND_TEXTURE_UNIT = 1;
	static constexpr unsigned int GRADIENT_TEXTURE_UNIT = 2;

	// Shader storage binding of the shape buffer (the layer buffer is binding 1).
	static constexpr unsigned int SHAPE_BUFFER_BINDING = 0;

	// Bytes per shape in the shape buffer: bandXform, shapeData, frame, walk (4 x 16).
	static constexpr unsigned int SHAPE_RECORD_BYTES = 64;

	explicit Atlas(uint32_t width = 512);

	// Takes over an atlas built elsewhere (read from a .slug file, say).
	explicit Atlas(slughorn::Atlas&& atlas);

	// A copy of the shapes, composites and gradients (built as the original is); its GPU side
	// is its own, made by its own packTextures().
	Atlas(const Atlas& other, const osg::CopyOp& copyop = osg::CopyOp::SHALLOW_COPY);

	// An osg::Object so that scene files (osgdb_serializers_osgslug) write an atlas once and
	// every drawable and texture of it refers to that one.
	META_Object(osgSlug, Atlas)

	// Builds what was added since the last build() (everything, the first time) and brings the
	// GPU side up to date: the first call makes the textures (curve RGBA32F and band RGBA16UI,
	// nearest filtered; gradient RGBA8, linear) and the shape buffer, and each later call makes
	// every graphics context upload, at its next draw, only the rows and shape records appended
	// since its last one. Grow an atlas that is being drawn through this, not build(): it builds
	// under the lock that the draw threads' uploads take. Throws as build() does (the atlas and
	// its GPU side then stay as they were).
	void packTextures();

	bool isPacked() const { return _curveTexture.valid(); }

	// Bytes of texture rows and shape records uploaded so far, all contexts together.
	uint64_t getUploadedBytes() const { return _uploadedBytes.load(std::memory_order_relaxed); }

	// The state every drawable of this atlas shares: textures, uniforms,
	// premultiplied blending, TRANSPARENT_BIN, depth test on with depth writes off, and the
	// texture width (#define OSGSLUG_WIDTH_SHIFT). The shape features a drawable's shaders compile
	// (gradients, even-odd, overlapping windings, cell tables, indirection tables) are chosen by
	// each drawable from its own layers, so they are not here. Merge it into a drawable's
	// StateSet (or put it on a parent node). Throws std::logic_error before packTextures().
	osg::ref_ptr<osg::StateSet> createDefaultStateSet() const;

	// One createDefaultStateSet(), made on first use and kept: every osgSlug::Text of this atlas
	// merges this one's attributes (the same objects), so Texts add no textures, uniforms or
	// programs of their own. Throws std::logic_error before packTextures().
	osg::StateSet* getSharedStateSet() const;

	osg::Texture2D* getCurveTexture() const;
	osg::Texture2D* getBandTexture() const;
	// One row per gradient (and spare rows, which nothing reads).
	osg::Texture2D* getGradientTexture() const;

	// Binds the shape records (SHAPE_RECORD_BYTES each, indexed by Shape::index) to shader
	// storage binding `index` on the current context, uploading what was appended first: what the
	// SSBO-path drawables do when they draw.
	void bindShapeBuffer(osg::State& state, unsigned int index) const;

	// The shape buffer's GL objects (the textures are the StateSets').
	void resizeGLObjectBuffers(unsigned int maxSize) override;
	void releaseGLObjects(osg::State* state = nullptr) const override;

	// True when some shape fills by the even-odd rule.
	bool usesEvenOdd() const;

	// True when some shape has overlapping windings (slughorn::Shape::windingOverlaps): only the
	// drawables that draw such a shape compile the shaders' per-crossing fill rule
	// (OSGSLUG_OVERLAPS), which costs about 1.5x per curve.
	bool usesWindingOverlaps() const;

protected:
	~Atlas() override;

private:
	friend class AtlasShapeBuffer;
	friend class AtlasTexture;
	friend class ShapeDrawable;

	// Copies the record of shape `index` into `record`; false while packTextures() has not packed
	// that shape (its texels and record are not on the GPU yet).
	bool packedShapeRecord(std::size_t index, records::ShapeRecord& record) const;

	// Taken by packTextures() while it builds and by the uploads while they read.
	mutable std::mutex _growMutex;
	// Counts the packTextures() calls; a context whose upload is older uploads again.
	std::atomic<uint64_t> _revision{0};
	mutable std::atomic<uint64_t> _uploadedBytes{0};
	osg::ref_ptr<AtlasTexture> _curveTexture;
	osg::ref_ptr<AtlasTexture> _bandTexture;
	osg::ref_ptr<AtlasTexture> _gradientTexture;
	// One per packed shape, by Shape::index: what the shape buffer holds.
	std::vector<records::ShapeRecord> _shapeRecords;
	osg::ref_ptr<AtlasShapeBuffer> _shapeBuffer;
	mutable osg::ref_ptr<osg::StateSet> _sharedStateSet;
};

// Shows only some layers of every drawable under `stateSet`: bit (layer index + 1) of the
// concatenated 32-bit words shows that layer; no words, or all zero, shows every layer. Compiles
// the mask into the shaders (OSGSLUG_LAYER_MASK) only while set; an empty mask removes it.
void setLayerMask(osg::StateSet* stateSet, const std::vector<uint32_t>& words);

// Switches every drawable under `stateSet` into debug mode `mode` (user guide 16.2.1: 1
// checkerboard bands, 2 band edges, 3 quad border, 4 heatmap, 5 heatmap + grid, 6 show quads);
// 0 removes the debug code. OSGSLUG_DEBUG=# in the environment does this in
// createDefaultStateSet(). Throws std::invalid_argument outside 0..6.
void setDebugMode(osg::StateSet* stateSet, int mode);

// Text rendering for every drawable under `stateSet` (user guide 16.2.3): four samples per
// pixel on a 2 x 2 grid along the shape's axes, each row and column sharing one ray (about twice
// a plain pixel's work), optional stem darkening, then coverage^gamma. Compiled in (OSGSLUG_TEXT)
// only while on; `enabled = false` removes it. Throws std::invalid_argument unless gamma > 0.
void setTextMode(osg::StateSet* stateSet, bool enabled, bool stemDarken = false, float gamma = 1.0f);

// How drawables find a pixel's coverage (slughorn::render::Quality is the CPU renderer's).
enum class QualityMode : uint8_t {
	Rays, // two rays through the pixel's center, each filtering the pixel's span along it (default)
	Exact // the area of the outline inside the pixel's square (a box filter), in closed form
};

// The quality mode of every drawable under `stateSet`. Exact compiles its code in
// (OSGSLUG_EXACT) only while set and replaces text mode's four samples (its stem darkening and
// gamma still apply); a shape whose windings overlap still gets the rays, whose fill rule it
// needs. Footprint pieces are each integrated exactly.
void setQualityMode(osg::StateSet* stateSet, QualityMode mode);

// The mode setQualityMode() set on `stateSet` itself (Rays if none).
QualityMode getQualityMode(const osg::StateSet* stateSet);

// Anisotropic footprints for every drawable under `stateSet`, like a texture's maximum
// anisotropy: a pixel whose footprint on the shape is more than 4 times longer than wide (steep
// perspective, past about 75 degrees) is cut along its long side into up to `maxPieces` pieces,
// each covered on its own, and averaged; without it such footprints blur edges that run along
// them (1 pixel at 85 degrees off by just over half). Compiled in (OSGSLUG_FOOTPRINT) only for
// maxPieces > 1; 1 removes it. On a GPU only the steep pixels pay; llvmpipe runs the branch for
// every pixel (about 1.6x). Throws std::invalid_argument outside 1..16.
void setFootprintPieces(osg::StateSet* stateSet, int maxPieces);

} // namespace osgSlug
