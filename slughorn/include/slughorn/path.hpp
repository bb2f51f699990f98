#pragma once

// Path: HTML-Canvas-style path authoring (Path2D plus its context's transform state), with the
// stroke style, sampling and fill curves a Canvas commits. Geometry is baked through the current
// transform (CTM) when each command is issued and kept in double precision until a commit rounds
// it once to slug_t.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "curve.hpp"
#include "matrix.hpp"
#include "scalar.hpp"

namespace slughorn::canvas {

class Canvas;

// Quadratic arcs per full turn for circles, ellipses, arcs and round caps/joins: the radial error
// of each arc is below 7.7e-5 of its radius and its length error below 4.1e-5 (relative).
inline constexpr uint32_t ARC_SEGMENTS_PER_TURN = 20;

// Largest distance of a stroke outline from the exact offset curves of its centerline (lines,
// quadratics and cubics alike), as a fraction of the stroke width.
inline constexpr slug_t STROKE_TOLERANCE = 1.0f / 1024;

// Tolerance of the cubic -> quadratic conversion when filling, as a fraction of the cubic's size
// (the largest side of its control-point box), so the curve count does not depend on scale.
inline constexpr slug_t CUBIC_RELATIVE_TOLERANCE = 1.0f / 4096;

// How an open sub-path's ends are drawn (HTML Canvas lineCap).
enum class LineCap : uint8_t {
	Butt,   // flat, at the end point
	Square, // flat, extended by half the width
	Round   // a half disk
};

// How two segments meet (HTML Canvas lineJoin).
enum class LineJoin : uint8_t {
	Miter, // sharp corner, beveled beyond the miter limit
	Bevel, // the corner cut straight
	Round  // a disk sector
};

// The stroke parameters; part of the state save()/restore() keep.
struct StrokeStyle {
	LineCap cap = LineCap::Butt;
	LineJoin join = LineJoin::Miter;
	// Largest miter length / width before a miter join falls back to bevel (HTML Canvas).
	slug_t miterLimit = 10;

	friend bool operator==(const StrokeStyle&, const StrokeStyle&) = default;
};

// A point of the centerline at a normalized arc length.
struct PathSample {
	slug_t x = 0;
	slug_t y = 0;
	// Direction of travel, radians from +x (atan2 of the tangent).
	slug_t angle = 0;
};

// A point of baked geometry (double precision until a commit rounds it).
struct PathPoint {
	double x = 0;
	double y = 0;

	friend bool operator==(const PathPoint&, const PathPoint&) = default;
};

// One segment of a sub-path: points[0] is its start, then 1 (line), 2 (quadratic) or 3 (cubic)
// further points; the last is its end.
struct PathSegment {
	enum class Kind : uint8_t { Line, Quadratic, Cubic };

	Kind kind = Kind::Line;
	PathPoint points[4];

	std::size_t order() const noexcept { return static_cast<std::size_t>(kind) + 1; }
	const PathPoint& start() const noexcept { return points[0]; }
	const PathPoint& end() const noexcept { return points[order()]; }
};

// A connected run of segments, each starting where the previous ends.
struct SubPath {
	PathPoint start;
	std::vector<PathSegment> segments;
	// Ended by closePath() (the closing line is a real segment when needed).
	bool closed = false;
	// Produced by strokePath(): a fill boundary that later strokes leave alone.
	bool outline = false;
};

// Geometry plus the current transform (CTM), like HTML Canvas Path2D with its context's transform
// state. Every builder method returns *this. Non-finite arguments throw std::invalid_argument
// naming the method; the state is then unchanged.
class Path {
public:
	// --- Path commands (coordinates go through the CTM) -------------------------------------

	// Starts a new sub-path at (x, y).
	Path& moveTo(slug_t x, slug_t y);
	// A straight segment; without a current point it acts as moveTo (HTML Canvas).
	Path& lineTo(slug_t x, slug_t y);
	// A quadratic Bézier; without a current point it starts at the control point.
	Path& quadTo(slug_t cx, slug_t cy, slug_t x, slug_t y);
	// A cubic Bézier (kept exact; filled and stroked through bounded-error quadratics).
	Path& bezierTo(slug_t c1x, slug_t c1y, slug_t c2x, slug_t c2y, slug_t x, slug_t y);
	// Closes the sub-path with a line back to its start; the next command starts a new sub-path
	// there. A no-op without a sub-path.
	Path& closePath();

	// --- Shape helpers: each clears the path first (arc() and arcTo() append) ----------------

	// A closed rectangle, counter-clockwise in y-up space for positive w and h.
	Path& rect(slug_t x, slug_t y, slug_t w, slug_t h);
	// A rectangle with circular corners of radius r (clamped to half the shorter side; r < 0
	// throws std::invalid_argument).
	Path& roundedRect(slug_t x, slug_t y, slug_t w, slug_t h, slug_t r);
	// A closed counter-clockwise circle; r < 0 throws, r == 0 leaves the path empty.
	Path& circle(slug_t cx, slug_t cy, slug_t r);
	// A closed counter-clockwise axis-aligned ellipse (same rules for the radii as circle()).
	Path& ellipse(slug_t cx, slug_t cy, slug_t rx, slug_t ry);
	// Appends a circular arc from startAngle to endAngle (radians from +x), connected to the
	// current point by a line (HTML Canvas). ccw = true sweeps towards increasing angles
	// (counter-clockwise in y-up space), false towards decreasing ones; a sweep of 2 pi or more
	// is a full circle.
	Path& arc(slug_t cx, slug_t cy, slug_t r, double startAngle, double endAngle, bool ccw = false);
	// A line towards (x1, y1) ending in an arc of radius r tangent to both lines current ->
	// (x1, y1) and (x1, y1) -> (x2, y2) (HTML Canvas arcTo). Degenerate cases (no turn, r == 0,
	// coincident points, a singular CTM) become lineTo(x1, y1).
	Path& arcTo(slug_t x1, slug_t y1, slug_t x2, slug_t y2, slug_t r);

	// --- Transform stack ---------------------------------------------------------------------

	// Pushes the CTM and the stroke style.
	Path& save();
	// Pops them; without a matching save() a no-op (HTML Canvas).
	Path& restore();
	Path& translate(slug_t tx, slug_t ty);
	// Counter-clockwise in y-up space.
	Path& rotate(double radians);
	Path& scale(slug_t sx, slug_t sy);
	Path& setTransform(const Matrix& m);
	Path& resetTransform();
	// The CTM, rounded to slug_t.
	Matrix getTransform() const;

	// --- Stroke style ---------------------------------------------------------------------------

	Path& setLineCap(LineCap cap);
	Path& setLineJoin(LineJoin join);
	// Throws std::invalid_argument unless finite and > 0.
	Path& setMiterLimit(slug_t limit);
	const StrokeStyle& strokeStyle() const noexcept { return _style; }

	// --- Stroke expansion --------------------------------------------------------------------

	// Replaces every centerline sub-path (not the outlines of earlier strokes) by the outline of
	// its stroke, `width` wide in CTM units (scaled by sqrt|det CTM|: exact for rotations,
	// uniform scales and flips), with the current caps, joins and miter limit. Open sub-paths get
	// caps, closed ones a join where they close; sub-paths are never connected. A sub-path of
	// zero length draws a disk (round cap), an axis-aligned square (square cap) or nothing (butt).
	// The outlines wind counter-clockwise (cw = true: clockwise, which subtracts coverage from a
	// counter-clockwise fill under the nonzero rule); they may overlap each other (inner sides of
	// joins, curves tighter than half the width), always with the same sign, so the nonzero rule
	// fills exactly the swept pen. Offset curves are quadratics within
	// STROKE_TOLERANCE * width of the exact offset (checked at sample points of every piece, bisected
	// until they pass), so the curve count depends on the shape, not its scale. Returns false when
	// nothing was drawn. Throws std::invalid_argument for a non-finite or non-positive width or a
	// singular CTM.
	bool strokePath(slug_t width, bool cw = false);

	// --- Sampling --------------------------------------------------------------------------------

	// The point and tangent at normalized arc length t (clamped to [0, 1]) over all segments of
	// all sub-paths in order (the gaps between sub-paths count nothing). The length table is built
	// on first use and kept until the geometry changes. A path of zero length gives its first
	// point with angle 0. Throws std::logic_error for a path without points and
	// std::invalid_argument for a NaN t. The cache makes concurrent calls on one Path unsafe.
	PathSample sample(double t) const;
	// Total length of all segments (baked space).
	slug_t arcLength() const;

	// --- Composition and access -------------------------------------------------------------

	// Appends other's sub-paths as they are (already baked; this CTM is not applied); other is
	// unchanged. The current point becomes other's.
	Path& addPath(const Path& other);
	// Removes all geometry; the CTM, its stack and the stroke style stay (HTML beginPath()).
	Path& clear();
	// True when there is no segment.
	bool empty() const noexcept;

	const std::vector<SubPath>& subPaths() const noexcept { return _subPaths; }

	// The fill curves in em-space (coordinates times `scale`): every sub-path closed by a line back
	// to its start if needed, exactly (same floats), cubics as quadratics within
	// CUBIC_RELATIVE_TOLERANCE of their size; zero-length segments are dropped.
	Curves toCurves(slug_t scale = 1) const;

private:
	struct Affine {
		double xx = 1, yx = 0, xy = 0, yy = 1, x0 = 0, y0 = 0;

		PathPoint apply(double x, double y) const;
		Affine then(const Affine& local) const; // this * local: local applies first
	};

	struct SavedState {
		Affine ctm;
		StrokeStyle style;
	};

	// One part [t0, t1] of a segment and the path length up to its end.
	struct LengthEntry {
		std::size_t subPath;
		std::size_t segment;
		double t0;
		double t1;
		double cumulative;
	};

	// The sub-path a new segment from `start` goes into (a new one after closePath()).
	SubPath& currentSubPath(const PathPoint& start);
	// Starts a sub-path at a baked point (moveTo without the CTM).
	void startSubPath(const PathPoint& start);
	void appendSegment(PathSegment segment);
	// An elliptical arc in user space (baked through the CTM), joined to the current point.
	void appendArc(double cx, double cy, double rx, double ry, double startAngle, double sweep);
	// Drops the cached length table.
	void geometryChanged() noexcept { _lengthTable.clear(); _lengthTableBuilt = false; }
	void buildLengthTable() const;

	std::vector<SubPath> _subPaths;
	// The current point (baked) and whether the next segment needs a new sub-path.
	std::optional<PathPoint> _current;
	bool _startNewSubPath = true;

	Affine _ctm;
	StrokeStyle _style;
	std::vector<SavedState> _stack;

	mutable std::vector<LengthEntry> _lengthTable;
	mutable bool _lengthTableBuilt = false;

	friend class Canvas;
};

} // namespace slughorn::canvas
