#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "composite_shape.hpp"
#include "curve.hpp"
#include "gradient.hpp"
#include "key.hpp"
#include "log.hpp"
#include "scalar.hpp"
#include "shape.hpp"
#include "transform.hpp"

namespace slughorn {

// Owns shapes, composites and gradients, and packs them on build() into GPU-ready textures
// (plain bytes, no GL). Texture layout: slughorn/FORMAT.md.
//
// An atlas grows: shapes, composites and gradients may be added after build(), and the next
// build() packs only those, appended after the texels already built. Shapes already built keep
// their texel positions and bytes exactly, so data already uploaded stays valid and only the rows
// getLastBuildChanges() names need uploading; an atlas grown shape by shape is byte-identical to
// one built in one go with the same insertion order.
class Atlas {
public:
	using Curve = slughorn::Curve;
	using Curves = slughorn::Curves;
	using Contours = slughorn::Contours;
	using Shape = slughorn::Shape;

	// Slots in an axis's indirection table; explicit splits snap to multiples of 1/32.
	static constexpr uint32_t INDIRECTION_SIZE = 32;

	// Named split positions k / 32, for ShapeInfo::splitsX / splitsY.
	static constexpr slug_t SPLIT_01 = 1.0f / 32, SPLIT_02 = 2.0f / 32, SPLIT_03 = 3.0f / 32,
		SPLIT_04 = 4.0f / 32, SPLIT_05 = 5.0f / 32, SPLIT_06 = 6.0f / 32, SPLIT_07 = 7.0f / 32,
		SPLIT_08 = 8.0f / 32, SPLIT_09 = 9.0f / 32, SPLIT_10 = 10.0f / 32, SPLIT_11 = 11.0f / 32,
		SPLIT_12 = 12.0f / 32, SPLIT_13 = 13.0f / 32, SPLIT_14 = 14.0f / 32, SPLIT_15 = 15.0f / 32,
		SPLIT_16 = 16.0f / 32, SPLIT_17 = 17.0f / 32, SPLIT_18 = 18.0f / 32, SPLIT_19 = 19.0f / 32,
		SPLIT_20 = 20.0f / 32, SPLIT_21 = 21.0f / 32, SPLIT_22 = 22.0f / 32, SPLIT_23 = 23.0f / 32,
		SPLIT_24 = 24.0f / 32, SPLIT_25 = 25.0f / 32, SPLIT_26 = 26.0f / 32, SPLIT_27 = 27.0f / 32,
		SPLIT_28 = 28.0f / 32, SPLIT_29 = 29.0f / 32, SPLIT_30 = 30.0f / 32, SPLIT_31 = 31.0f / 32;

	// Most bands per axis (uniform bands; indirect axes have at most INDIRECTION_SIZE).
	static constexpr uint32_t MAX_BANDS = 256;
	// Most rows of a texture (GL_MAX_TEXTURE_SIZE of common hardware and llvmpipe); the
	// default of setMaxTextureHeight().
	static constexpr uint32_t MAX_TEXTURE_HEIGHT = 16384;
	// Largest texture width accepted by the constructor.
	static constexpr uint32_t MAX_TEXTURE_WIDTH = 16384;
	// Band offsets and curve references are 16-bit: per-shape limits in texels.
	static constexpr uint32_t MAX_BAND_BLOCK_TEXELS = 65536;
	static constexpr uint32_t MAX_SHAPE_CURVE_TEXELS = 65536;

	// A band placement policy: curves -> {splitsX, splitsY}, normalized to [0, 1].
	using SplitStrategy = std::function<std::pair<std::vector<slug_t>, std::vector<slug_t>>(const Curves&)>;

	// What a backend (or you) hands the atlas for one shape.
	struct ShapeInfo {
		using Origin = slughorn::Origin;

		// Em-space curves; contours are closed (nonzero/even-odd fill).
		Curves curves;
		// Band counts per axis; 0 = chosen automatically. Ignored on an axis with splits.
		uint32_t numBandsX = 0;
		uint32_t numBandsY = 0;
		// Explicit band boundaries in (0, 1), snapped to multiples of 1/INDIRECTION_SIZE.
		std::vector<slug_t> splitsX;
		std::vector<slug_t> splitsY;
		// True: shift the curves so `origin` becomes (0, 0) and return the shift; metrics come
		// from the curve extent. False: store the curves as given, return a zero Transform, and
		// take the metrics below (or the curve extent when width and height are both 0).
		bool autoMetrics = true;
		Origin origin;
		FillRule fillRule = FillRule::NonZero;
		// Metrics used when autoMetrics is false (a font's horiBearing, width, height).
		slug_t bearingX = 0;
		slug_t bearingY = 0;
		slug_t width = 0;
		slug_t height = 0;
		// Layout advance (em-space), either way.
		slug_t advance = 0;
	};

	enum class TextureFormat : uint8_t { RGBA32F, RGBA16UI, RGBA8 };

	// One texture as bytes: width x height texels of `format`, rows bottom to top as GL takes them.
	struct TextureData {
		uint32_t width = 0;
		uint32_t height = 0;
		TextureFormat format = TextureFormat::RGBA8;
		std::vector<uint8_t> bytes;

		friend bool operator==(const TextureData&, const TextureData&) = default;
	};

	// Rows [begin, end) of a texture, or entries [begin, end) of a table; empty when begin == end.
	struct Range {
		uint32_t begin = 0;
		uint32_t end = 0;

		bool empty() const noexcept { return begin == end; }
		friend bool operator==(const Range&, const Range&) = default;
	};

	// What the last build() wrote: the rows of each texture whose bytes changed (the row the
	// previous build ended in included) and the shape indices and gradient ids it packed.
	struct BuildChanges {
		Range curveRows;
		Range bandRows;
		Range gradientRows;
		Range shapes;    // Shape::index
		Range gradients; // gradient id - 1, as the gradient texture's rows

		friend bool operator==(const BuildChanges&, const BuildChanges&) = default;
	};

	// The three textures build() produces.
	struct Textures {
		TextureData curveTexture;    // RGBA32F
		TextureData bandTexture;     // RGBA16UI
		TextureData gradientTexture; // RGBA8, 256 x gradient count (height 0 without gradients)
	};

	// Counters for tuning; filled by build().
	struct PackingStats {
		uint32_t shapes = 0;
		uint32_t emptyShapes = 0;
		uint32_t composites = 0;
		uint32_t gradients = 0;
		uint32_t curves = 0;             // curves stored
		uint32_t contourRuns = 0;        // runs of endpoint-sharing curves in the curve texture
		uint32_t curveTexels = 0;        // texels used in the curve texture
		uint32_t bands = 0;              // horizontal + vertical bands, all shapes
		uint32_t indirectionTables = 0;  // axes using a slot table
		uint32_t bandHeaderTexels = 0;
		uint32_t bandListEntries = 0;    // curve references stored
		uint32_t sharedBandLists = 0;    // bands reusing an identical list of the same shape
		uint32_t axisParallelDropped = 0; // (curve, band) pairs skipped: line parallel to the band
		uint32_t bandTexels = 0;         // texels used in the band texture
		uint32_t textureWidth = 0;
		uint32_t curveTextureHeight = 0;
		uint32_t bandTextureHeight = 0;

		friend bool operator==(const PackingStats&, const PackingStats&) = default;
	};

	// Everything a built atlas consists of: what a deserializer hands to restore().
	struct BuiltParts {
		uint32_t width = 512;
		std::vector<Shape> shapes;
		std::vector<std::pair<Key, CompositeShape>> composites;
		std::vector<GradientInfo> gradients;
		Textures textures;
		PackingStats stats;
		// Whether restore() checks each cell table against its band lists and curves (FORMAT.md,
		// "Reading untrusted files"). Only a reader that has matched the parts' bytes with the
		// digest their writer stored may clear it: the check is half of a .slugb read.
		bool checkCellTables = true;
	};

	// A built, immutable atlas from its parts. Checks what the parts must agree on (width,
	// texture sizes and formats, unique keys, shape indices, gradient rows, and per shape its
	// frame, band parameters, positions inside the textures and band block: tables, headers,
	// lists, curve references and, unless parts.checkCellTables is false, cell table, as
	// render::decode checks them) and throws std::invalid_argument saying which part is wrong.
	static Atlas restore(BuiltParts parts);

	// `width` is the texture width in texels: a power of two in [16, MAX_TEXTURE_WIDTH],
	// else std::invalid_argument.
	explicit Atlas(uint32_t width = 512);

	// Registers a shape (packed by the next build()). Returns the local-origin Transform, or
	// nothing when `key` is already present (the existing shape is kept, never overwritten; the
	// log says so). Throws std::invalid_argument naming the key for non-finite curves or bad
	// splits.
	std::optional<Transform> addShape(const Key& key, ShapeInfo info);

	// addShape() of each entry in order, with the same results, log lines and exceptions (the
	// entries before a throwing one stay added); large batches are checked and measured on
	// several threads.
	std::vector<std::optional<Transform>> addShapes(std::vector<std::pair<Key, ShapeInfo>> entries);

	// Registers a composite; false (and a log line) when `key` is already present.
	bool addComposite(const Key& key, CompositeShape composite);

	// Registers a gradient and returns its 1-based id (its row once built). Throws
	// std::invalid_argument when the gradient is unusable (no stops, t outside [0, 1],
	// non-finite or singular transform).
	uint32_t addGradient(GradientInfo gradient);

	// Packs what was added since the last build() (everything, the first time) into the
	// textures, after what is built. Throws std::length_error when a layout limit is exceeded
	// (the message names the shape and the limit); then everything added since the last
	// build() is removed again and the atlas is as that build left it.
	const Textures& build();

	// True once build() has succeeded (later additions wait for the next one: hasPendingChanges).
	bool is_built() const noexcept { return _built; }

	// True when shapes, composites or gradients were added since the last build() (or none ran).
	bool hasPendingChanges() const noexcept;

	// Shapes [0, builtShapeCount()) have their GPU fields; later ones wait for build().
	std::size_t builtShapeCount() const noexcept { return _builtShapes; }

	// What the last build() changed (everything, after the first; nothing, after restore()).
	const BuildChanges& getLastBuildChanges() const noexcept { return _changes; }

	// The most rows build() may give a texture, in [1, MAX_TEXTURE_HEIGHT] (a renderer passes its
	// GL_MAX_TEXTURE_SIZE). Throws std::invalid_argument outside that range or below the rows
	// already built.
	void setMaxTextureHeight(uint32_t rows);
	uint32_t getMaxTextureHeight() const noexcept { return _maxTextureHeight; }

	// The shape for `key` (metrics and curves before build, GPU fields after), or nullptr.
	const Shape* getShape(const Key& key) const;

	// The shape's curves split into contours; empty when the key is unknown.
	Contours getShapeContours(const Key& key) const;

	// The composite for `key`, or nullptr.
	const CompositeShape* getComposite(const Key& key) const;

	// All shapes, in insertion order (= Shape::index order).
	const std::vector<Shape>& shapes() const noexcept { return _shapes; }
	// Composite keys in insertion order.
	const std::vector<Key>& compositeKeys() const noexcept { return _compositeKeys; }
	// Gradients; id = position + 1.
	const std::vector<GradientInfo>& gradients() const noexcept { return _gradients; }

	const PackingStats& getPackingStats() const noexcept { return _stats; }
	const TextureData& getCurveTextureData() const noexcept { return _textures.curveTexture; }
	const TextureData& getBandTextureData() const noexcept { return _textures.bandTexture; }
	const TextureData& getGradientTextureData() const noexcept { return _textures.gradientTexture; }
	const Textures& textures() const noexcept { return _textures; }

	uint32_t width() const noexcept { return _width; }

	// Where diagnostics go (skipped duplicates, band choices).
	void setLogCallback(LogCallback log) { _log = std::move(log); }

	// Even splits: (n - 1) interior fractions per axis.
	static std::pair<std::vector<slug_t>, std::vector<slug_t>> computeUniformSplits(
		const Curves& curves, uint32_t numBandsX, uint32_t numBandsY);

	// Splits at the lowest-density valleys of the curves' extents (a comparison baseline;
	// it usually loses to uniform placement).
	static std::pair<std::vector<slug_t>, std::vector<slug_t>> computeAdaptiveSplits(
		const Curves& curves, uint32_t numBandsX, uint32_t numBandsY);

	// At most numBandsX x numBandsY bands (at most INDIRECTION_SIZE per axis) placed on the
	// indirection slots to minimize the expected curves a fragment evaluates, averaged over the
	// shape's box (both rays, the shader's early exit modeled); bands that would not lower that
	// cost are left out.
	static std::pair<std::vector<slug_t>, std::vector<slug_t>> computeCostSplits(
		const Curves& curves, uint32_t numBandsX, uint32_t numBandsY);

private:
	void log(int level, const std::string& message) const;
	// Packs the shapes and gradients added since the last build; build() without the rollback.
	void buildPending();
	// Removes everything added since the last build.
	void discardPending();

	// A shape checked and measured by addShape's thread-safe half; store() files it.
	struct CheckedShape;

	// addShape's checks and measurements: touches nothing but its arguments, so that shapes can
	// be checked on several threads.
	static CheckedShape check(const Key& key, ShapeInfo info);
	Transform store(CheckedShape checked);

	uint32_t _width;
	uint32_t _maxTextureHeight = MAX_TEXTURE_HEIGHT;
	bool _built = false;
	// How much of each list the last build() packed.
	std::size_t _builtShapes = 0;
	std::size_t _builtComposites = 0;
	std::size_t _builtGradients = 0;
	std::vector<Shape> _shapes;
	// Requested band counts of the shapes after _builtShapes (0 = automatic), consumed by build().
	struct BandRequest {
		uint32_t numBandsX = 0;
		uint32_t numBandsY = 0;
	};
	std::vector<BandRequest> _bandRequests;
	std::unordered_map<Key, std::size_t> _shapeIndex;
	std::vector<Key> _compositeKeys;
	std::unordered_map<Key, CompositeShape> _composites;
	std::vector<GradientInfo> _gradients;
	Textures _textures;
	PackingStats _stats;
	BuildChanges _changes;
	LogCallback _log;
};

} // namespace slughorn
