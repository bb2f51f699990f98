#pragma once

// The Canvas API: a CompositeShape builder that commits paths (Path, path.hpp) into an Atlas as
// shapes and layers, with gradients and text.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>
#include <utility>
#include <vector>

#include "atlas.hpp"
#include "color.hpp"
#include "composite_shape.hpp"
#include "curve.hpp"
#include "font_metrics.hpp"
#include "gradient.hpp"
#include "key.hpp"
#include "layer.hpp"
#include "matrix.hpp"
#include "path.hpp"
#include "scalar.hpp"
#include "shape.hpp"

namespace slughorn::canvas {

// Glyph advance (in ems) used by text() for a codepoint that is not in the atlas.
inline constexpr slug_t MISSING_GLYPH_ADVANCE = 0.6f;

// Where text()'s y refers to (fractions from FontMetrics, times the font size).
enum class TextAnchorY : uint8_t {
	Baseline,  // the baseline
	CapCenter, // half the cap height above the baseline
	CapTop,    // the cap height above the baseline
	XCenter    // half the x-height above the baseline
};

// Where text()'s x refers to: the start, middle or end of the run's total advance.
enum class TextAlignX : uint8_t { Left, Center, Right };

// text()'s placement arithmetic over FontMetrics (slughorn::text::layout aligns each line with
// textAlignShift): how far the baseline lies below the anchor, in ems, and how far the run
// starts left of the anchor for a run `advance` long.
double textAnchorRise(const FontMetrics& metrics, TextAnchorY anchorY);
double textAlignShift(double advance, TextAlignX alignX);

// A gradient authored on a Canvas. `info` is in the canvas's baked space (authoring space with the
// CTM of creation applied) and registered as atlas gradient `id` for commits with scale 1; other
// scales register a rescaled copy.
struct GradientHandle {
	GradientInfo info;
	uint32_t id = 0;
	// For sweeps, which need the center and angles to rescale (a matrix scale means the span).
	double sweepCenterX = 0;
	double sweepCenterY = 0;
	double sweepStart = 0;
	double sweepSpan = 0;
};

// A stateful CompositeShape builder over an Atlas: forwards the Path API to an implicit path and
// commits paths as atlas shapes plus layers of the composite in progress.
class Canvas {
public:
	using Origin = Atlas::ShapeInfo::Origin;

	// Auto keys come from `keys` ("shape_0", "shape_1", ... by default), skipping keys the atlas
	// already has. The atlas must outlive the canvas.
	explicit Canvas(Atlas& atlas, KeyIterator keys = KeyIterator());

	// --- Forwarded Path API (on the implicit path) -------------------------------------------
	Canvas& beginPath();
	Canvas& moveTo(slug_t x, slug_t y);
	Canvas& lineTo(slug_t x, slug_t y);
	Canvas& quadTo(slug_t cx, slug_t cy, slug_t x, slug_t y);
	Canvas& bezierTo(slug_t c1x, slug_t c1y, slug_t c2x, slug_t c2y, slug_t x, slug_t y);
	Canvas& closePath();
	Canvas& rect(slug_t x, slug_t y, slug_t w, slug_t h);
	Canvas& roundedRect(slug_t x, slug_t y, slug_t w, slug_t h, slug_t r);
	Canvas& circle(slug_t cx, slug_t cy, slug_t r);
	Canvas& ellipse(slug_t cx, slug_t cy, slug_t rx, slug_t ry);
	Canvas& arc(slug_t cx, slug_t cy, slug_t r, double startAngle, double endAngle, bool ccw = false);
	Canvas& arcTo(slug_t x1, slug_t y1, slug_t x2, slug_t y2, slug_t r);
	Canvas& save();
	Canvas& restore();
	Canvas& translate(slug_t tx, slug_t ty);
	Canvas& rotate(double radians);
	Canvas& scale(slug_t sx, slug_t sy);
	Canvas& setTransform(const Matrix& m);
	Canvas& resetTransform();
	Canvas& setLineCap(LineCap cap);
	Canvas& setLineJoin(LineJoin join);
	Canvas& setMiterLimit(slug_t limit);
	Canvas& addPath(const Path& other);
	// See Path::strokePath(); returns bool, so a chain ends here.
	bool strokePath(slug_t width, bool cw = false);

	// A copy of the implicit path.
	Path path() const { return _path; }

	// --- Commit state ----------------------------------------------------------------------------

	// Fill rule of the shapes fill(), fillGradient() and defineShape() commit (strokes are always
	// nonzero: their outlines overlap themselves).
	Canvas& setFillRule(FillRule rule);
	// Band placement for the shapes committed from now on: a strategy, or explicit splits (which
	// take precedence); clearSplits() removes both (automatic bands).
	Canvas& setSplitStrategy(Atlas::SplitStrategy strategy);
	Canvas& setSplits(std::vector<slug_t> splitsX, std::vector<slug_t> splitsY);
	Canvas& clearSplits();

	// --- Commit verbs ----------------------------------------------------------------------------
	// `scale` maps authoring (baked) coordinates to em-space; an explicit Origin is a point in
	// CTM coordinates (as moveTo takes). A commit of a path without geometry throws
	// std::logic_error; an explicit key already in the atlas throws std::invalid_argument. The
	// returned Layer is also appended to the composite in progress. The implicit path keeps its
	// geometry; an explicit path is only read.

	Layer fill(Color color, slug_t scale = 1, Origin origin = {});
	Layer fill(Color color, slug_t scale, Key key, Origin origin = {});
	Layer fill(const Path& path, Color color, slug_t scale = 1, Origin origin = {});
	Layer fill(const Path& path, Color color, slug_t scale, Key key, Origin origin = {});

	// strokePath(width) then fill.
	Layer stroke(slug_t width, Color color, slug_t scale = 1, Origin origin = {});
	Layer stroke(slug_t width, Color color, slug_t scale, Key key, Origin origin = {});
	Layer stroke(const Path& path, slug_t width, Color color, slug_t scale = 1, Origin origin = {});
	Layer stroke(const Path& path, slug_t width, Color color, slug_t scale, Key key, Origin origin = {});

	Layer fillGradient(const GradientHandle& gradient, slug_t scale = 1, Origin origin = {});
	Layer fillGradient(const GradientHandle& gradient, slug_t scale, Key key, Origin origin = {});
	Layer fillGradient(const Path& path, const GradientHandle& gradient, slug_t scale = 1, Origin origin = {});
	Layer fillGradient(const Path& path, const GradientHandle& gradient, slug_t scale, Key key, Origin origin = {});

	Layer strokeGradient(slug_t width, const GradientHandle& gradient, slug_t scale = 1, Origin origin = {});
	Layer strokeGradient(slug_t width, const GradientHandle& gradient, slug_t scale, Key key, Origin origin = {});
	Layer strokeGradient(const Path& path, slug_t width, const GradientHandle& gradient, slug_t scale = 1,
		Origin origin = {});
	Layer strokeGradient(const Path& path, slug_t width, const GradientHandle& gradient, slug_t scale, Key key,
		Origin origin = {});

	// Registers the geometry as shape `key` without a layer; false when the key is already taken
	// (the atlas keeps its shape). Throws std::logic_error for a path without geometry.
	bool defineShape(Key key, slug_t scale = 1, Origin origin = {});
	bool defineShape(const Path& path, Key key, slug_t scale = 1, Origin origin = {});

	// --- Composite management ------------------------------------------------------------------

	// Discards the composite in progress and clears the path.
	Canvas& beginComposite();
	// Em-space advance of the composite in progress.
	Canvas& setAdvance(slug_t advance);
	// The composite in progress; then beginComposite(). Not registered.
	CompositeShape finalize();
	// Registers the composite as `key` and returns it; then beginComposite(). Throws
	// std::invalid_argument (state unchanged) when the key is already taken.
	CompositeShape finalize(Key key);

	// --- Gradients (coordinates go through the CTM, like path commands) ---------------------------

	// Throws std::invalid_argument for coincident points, r1 <= 0, r0 outside [0, r1), a zero or
	// over-2-pi sweep, a sweep under a CTM that is not a similarity, or bad stops. `spread` says
	// what lies past the ends (GradientInfo::Spread).
	GradientHandle createLinearGradient(slug_t x0, slug_t y0, slug_t x1, slug_t y1, std::vector<GradientStop> stops,
		GradientInfo::Spread spread = GradientInfo::Spread::Pad);
	GradientHandle createRadialGradient(slug_t cx, slug_t cy, slug_t r0, slug_t r1, std::vector<GradientStop> stops,
		GradientInfo::Spread spread = GradientInfo::Spread::Pad);
	// The two-circle radial gradient from the circle (x0, y0, r0) (t = 0) to (x1, y1, r1) (t = 1),
	// as the HTML canvas and SVG's focal point (fx, fy, fr) to (cx, cy, r) draw it (GradientInfo);
	// throws unless r0 >= 0, r1 > 0, the circles differ and the start lies within
	// MAX_FOCAL_REACH end radii.
	GradientHandle createRadialGradient(slug_t x0, slug_t y0, slug_t r0, slug_t x1, slug_t y1, slug_t r1,
		std::vector<GradientStop> stops, GradientInfo::Spread spread = GradientInfo::Spread::Pad);
	GradientHandle createSweepGradient(slug_t cx, slug_t cy, double startAngle, double endAngle,
		std::vector<GradientStop> stops, GradientInfo::Spread spread = GradientInfo::Spread::Pad);

	// --- Text (glyph shapes keyed by codepoint must already be in the atlas) --------------------

	// Places one layer per drawing glyph of the UTF-8 `text` (missing glyphs and glyphs without
	// curves only advance, missing ones by MISSING_GLYPH_ADVANCE em): Layer::scale = the font size
	// in baked units (fontSize * sqrt|det CTM|), Layer::transform = the pen position. Laid out by
	// slughorn::text::layout: '\n' starts a line metrics.lineHeightRatio() lower, mixed directions
	// are reordered by the bidi algorithm (each glyph drawn as its codepoint's shape: no shaping).
	// (x, y) goes through the CTM; anchoring and alignment (per line) are measured in baked space
	// from `metrics` and the glyph advances. Throws std::invalid_argument for invalid UTF-8 or a
	// non-finite or non-positive font size.
	Canvas& text(std::string_view text, slug_t fontSize, slug_t x, slug_t y, Color color,
		const FontMetrics& metrics, TextAnchorY anchorY = TextAnchorY::Baseline,
		TextAlignX alignX = TextAlignX::Left);

	// The glyph outlines of text() (from Atlas::getShapeContours) stroked `width` wide with the
	// current stroke style, committed as one auto-keyed shape; returns its layer. Throws
	// std::logic_error when no glyph has an outline.
	Layer strokeText(std::string_view text, slug_t fontSize, slug_t x, slug_t y, slug_t width, Color color,
		const FontMetrics& metrics, TextAnchorY anchorY = TextAnchorY::Baseline,
		TextAlignX alignX = TextAlignX::Left);

	Atlas& atlas() noexcept { return _atlas; }

private:
	// Registers `path` as `key` (auto key when empty); the transform addShape returned, or nothing
	// when an explicit key was taken.
	std::optional<std::pair<Key, Transform>> commitShape(const Path& path, std::optional<Key> key, slug_t scale,
		const Origin& origin, FillRule rule, const char* verb);
	// commitShape() plus a layer appended to the composite; a taken explicit key throws.
	Layer commitLayer(const Path& path, std::optional<Key> key, slug_t scale, const Origin& origin, FillRule rule,
		const char* verb, Color color, const GradientHandle* gradient);
	// The atlas gradient id of `gradient` for a shape committed at `scale` whose curves were
	// shifted by `origin` (registering a transformed copy unless both are the identity).
	uint32_t gradientFor(const GradientHandle& gradient, slug_t scale, const Transform& origin);
	// The next auto key not yet in the atlas.
	Key nextShapeKey();

	struct GlyphRun {
		// A glyph's codepoint and pen position (baked).
		struct Glyph {
			uint32_t codepoint;
			double x;
			double y;
		};

		double size = 0; // the font size (baked)
		std::vector<Glyph> glyphs;
	};
	GlyphRun layoutText(std::string_view text, slug_t fontSize, slug_t x, slug_t y, const FontMetrics& metrics,
		TextAnchorY anchorY, TextAlignX alignX, const char* verb) const;

	Atlas& _atlas;
	KeyIterator _keys;
	Path _path;
	CompositeShape _composite;
	FillRule _fillRule = FillRule::NonZero;
	Atlas::SplitStrategy _splitStrategy;
	std::vector<slug_t> _splitsX;
	std::vector<slug_t> _splitsY;
};

} // namespace slughorn::canvas
