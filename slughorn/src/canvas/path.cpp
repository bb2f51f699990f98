// Path: commands, shape helpers, the transform stack, composition, and the fill curves.

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "canvas/arc_quadratics.hpp"
#include "canvas/stroke_outline.hpp"
#include "slughorn/path.hpp"
#include "slughorn/detail/cubic_to_quadratic.hpp"

namespace slughorn::canvas {

namespace {

constexpr double TURN = 2.0 * std::numbers::pi;

void requireFinite(const char* method, std::initializer_list<double> values) {
	for(double v : values) {
		if(std::isfinite(v)) continue;

		std::ostringstream why;

		why << "Path::" << method << ": non-finite argument (";

		const char* separator = "";

		for(double w : values) {
			why << separator << w;
			separator = ", ";
		}

		why << ")";

		throw std::invalid_argument(why.str());
	}
}

PathSegment line(const PathPoint& a, const PathPoint& b) {
	PathSegment s;

	s.kind = PathSegment::Kind::Line;
	s.points[0] = a;
	s.points[1] = b;

	return s;
}

// The rounded em-space value of a baked coordinate.
slug_t em(double v, double scale) {
	return cv(v * scale);
}

} // namespace

PathPoint Path::Affine::apply(double x, double y) const {
	return {xx * x + xy * y + x0, yx * x + yy * y + y0};
}

Path::Affine Path::Affine::then(const Affine& local) const {
	return {xx * local.xx + xy * local.yx, yx * local.xx + yy * local.yx, xx * local.xy + xy * local.yy,
		yx * local.xy + yy * local.yy, xx * local.x0 + xy * local.y0 + x0, yx * local.x0 + yy * local.y0 + y0};
}

SubPath& Path::currentSubPath(const PathPoint& start) {
	if(_startNewSubPath || _subPaths.empty()) {
		SubPath sub;

		sub.start = start;
		_subPaths.push_back(std::move(sub));
		_startNewSubPath = false;
	}

	return _subPaths.back();
}

void Path::startSubPath(const PathPoint& start) {
	// A sub-path that is only a point is replaced, not kept.
	if(!_subPaths.empty() && _subPaths.back().segments.empty()) _subPaths.pop_back();

	SubPath sub;

	sub.start = start;
	_subPaths.push_back(std::move(sub));
	_startNewSubPath = false;
	_current = start;
	geometryChanged();
}

void Path::appendSegment(PathSegment segment) {
	currentSubPath(segment.start()).segments.push_back(segment);
	_current = segment.end();
	geometryChanged();
}

Path& Path::moveTo(slug_t x, slug_t y) {
	requireFinite("moveTo", {x, y});

	startSubPath(_ctm.apply(x, y));

	return *this;
}

Path& Path::lineTo(slug_t x, slug_t y) {
	requireFinite("lineTo", {x, y});

	if(!_current) return moveTo(x, y);

	appendSegment(line(*_current, _ctm.apply(x, y)));

	return *this;
}

Path& Path::quadTo(slug_t cx, slug_t cy, slug_t x, slug_t y) {
	requireFinite("quadTo", {cx, cy, x, y});

	if(!_current) moveTo(cx, cy);

	PathSegment s;

	s.kind = PathSegment::Kind::Quadratic;
	s.points[0] = *_current;
	s.points[1] = _ctm.apply(cx, cy);
	s.points[2] = _ctm.apply(x, y);
	appendSegment(s);

	return *this;
}

Path& Path::bezierTo(slug_t c1x, slug_t c1y, slug_t c2x, slug_t c2y, slug_t x, slug_t y) {
	requireFinite("bezierTo", {c1x, c1y, c2x, c2y, x, y});

	if(!_current) moveTo(c1x, c1y);

	PathSegment s;

	s.kind = PathSegment::Kind::Cubic;
	s.points[0] = *_current;
	s.points[1] = _ctm.apply(c1x, c1y);
	s.points[2] = _ctm.apply(c2x, c2y);
	s.points[3] = _ctm.apply(x, y);
	appendSegment(s);

	return *this;
}

Path& Path::closePath() {
	if(_subPaths.empty() || _startNewSubPath) return *this;

	SubPath& sub = _subPaths.back();

	if(sub.segments.empty()) return *this;

	if(sub.segments.back().end() != sub.start) sub.segments.push_back(line(sub.segments.back().end(), sub.start));

	sub.closed = true;
	_current = sub.start;
	_startNewSubPath = true;
	geometryChanged();

	return *this;
}

void Path::appendArc(double cx, double cy, double rx, double ry, double startAngle, double sweep) {
	const PathPoint first = arcPoint(cx, cy, rx, ry, startAngle);
	const PathPoint start = _ctm.apply(first.x, first.y);

	if(!_current) startSubPath(start);
	else if(*_current != start) appendSegment(line(*_current, start));

	for(const ArcPiece& piece : arcQuadratics(cx, cy, rx, ry, startAngle, sweep)) {
		PathSegment s;

		s.kind = PathSegment::Kind::Quadratic;
		s.points[0] = *_current;
		s.points[1] = _ctm.apply(piece.control.x, piece.control.y);
		s.points[2] = _ctm.apply(piece.end.x, piece.end.y);
		appendSegment(s);
	}
}

Path& Path::rect(slug_t x, slug_t y, slug_t w, slug_t h) {
	requireFinite("rect", {x, y, w, h});
	clear();

	return moveTo(x, y).lineTo(x + w, y).lineTo(x + w, y + h).lineTo(x, y + h).closePath();
}

Path& Path::roundedRect(slug_t x, slug_t y, slug_t w, slug_t h, slug_t r) {
	requireFinite("roundedRect", {x, y, w, h, r});

	if(r < 0) throw std::invalid_argument("Path::roundedRect: negative corner radius " + std::to_string(r));

	// Normalized to positive extents, so the outline is counter-clockwise whatever the signs.
	const double left = std::min<double>(x, double(x) + double(w));
	const double bottom = std::min<double>(y, double(y) + double(h));
	const double width = std::fabs(double(w));
	const double height = std::fabs(double(h));
	const double radius = std::min({double(r), 0.5 * width, 0.5 * height});

	if(radius <= 0) return rect(x, y, w, h);

	clear();

	const double right = left + width;
	const double top = bottom + height;
	const double quarter = 0.5 * std::numbers::pi;
	startSubPath(_ctm.apply(left + radius, bottom));
	appendArc(right - radius, bottom + radius, radius, radius, -quarter, quarter);
	appendArc(right - radius, top - radius, radius, radius, 0, quarter);
	appendArc(left + radius, top - radius, radius, radius, quarter, quarter);
	appendArc(left + radius, bottom + radius, radius, radius, 2 * quarter, quarter);

	// The last arc ends where the outline started, up to rounding: make it exact.
	SubPath& built = _subPaths.back();

	built.segments.back().points[2] = built.start;
	_current = built.start;

	return closePath();
}

Path& Path::circle(slug_t cx, slug_t cy, slug_t r) {
	requireFinite("circle", {cx, cy, r});

	if(r < 0) throw std::invalid_argument("Path::circle: negative radius " + std::to_string(r));

	return ellipse(cx, cy, r, r);
}

Path& Path::ellipse(slug_t cx, slug_t cy, slug_t rx, slug_t ry) {
	requireFinite("ellipse", {cx, cy, rx, ry});

	if(rx < 0 || ry < 0) {
		throw std::invalid_argument("Path::ellipse: negative radius (" + std::to_string(rx) + ", " +
			std::to_string(ry) + ")");
	}

	clear();

	if(rx == 0 || ry == 0) return *this;

	appendArc(cx, cy, rx, ry, 0, TURN);

	SubPath& built = _subPaths.back();

	built.segments.back().points[2] = built.start;
	_current = built.start;

	return closePath();
}

Path& Path::arc(slug_t cx, slug_t cy, slug_t r, double startAngle, double endAngle, bool ccw) {
	requireFinite("arc", {cx, cy, r, startAngle, endAngle});

	if(r < 0) throw std::invalid_argument("Path::arc: negative radius " + std::to_string(r));

	const double delta = ccw ? endAngle - startAngle : startAngle - endAngle;
	// The remainder of a turn, exact at any magnitude (delta - TURN floor(delta / TURN) is not:
	// for angles near 1e22 it came out near 1e22 itself).
	const double remainder = std::fmod(delta, TURN);
	const double magnitude = delta >= TURN ? TURN : (remainder < 0 ? remainder + TURN : remainder);

	appendArc(cx, cy, r, r, startAngle, ccw ? magnitude : -magnitude);

	return *this;
}

Path& Path::arcTo(slug_t x1, slug_t y1, slug_t x2, slug_t y2, slug_t r) {
	requireFinite("arcTo", {x1, y1, x2, y2, r});

	if(r < 0) throw std::invalid_argument("Path::arcTo: negative radius " + std::to_string(r));

	if(!_current) return moveTo(x1, y1);

	// The current point in user space (the construction is done there, then baked).
	const double det = _ctm.xx * _ctm.yy - _ctm.xy * _ctm.yx;

	if(det == 0.0 || !std::isfinite(det)) return lineTo(x1, y1);

	const double px = _current->x - _ctm.x0;
	const double py = _current->y - _ctm.y0;
	const double x0 = (_ctm.yy * px - _ctm.xy * py) / det;
	const double y0 = (-_ctm.yx * px + _ctm.xx * py) / det;

	const double ux = x0 - x1;
	const double uy = y0 - y1;
	const double vx = double(x2) - x1;
	const double vy = double(y2) - y1;
	const double lu = std::hypot(ux, uy);
	const double lv = std::hypot(vx, vy);

	if(lu == 0 || lv == 0 || r == 0) return lineTo(x1, y1);

	const double cross = ux * vy - uy * vx;
	const double cosine = std::clamp((ux * vx + uy * vy) / (lu * lv), -1.0, 1.0);
	const double between = std::acos(cosine); // angle at (x1, y1) between the two lines

	if(std::fabs(cross) <= 1e-12 * lu * lv || between <= 0) return lineTo(x1, y1);

	const double reach = double(r) / std::tan(0.5 * between);
	const double t1x = x1 + ux / lu * reach;
	const double t1y = y1 + uy / lu * reach;
	const double bx = ux / lu + vx / lv;
	const double by = uy / lu + vy / lv;
	const double lb = std::hypot(bx, by);
	const double centerDistance = double(r) / std::sin(0.5 * between);
	const double cx = x1 + bx / lb * centerDistance;
	const double cy = y1 + by / lb * centerDistance;
	const double start = std::atan2(t1y - cy, t1x - cx);
	// cross < 0: the path turns left (counter-clockwise) at (x1, y1).
	const double sweep = (std::numbers::pi - between) * (cross < 0 ? 1.0 : -1.0);

	appendArc(cx, cy, r, r, start, sweep);

	return *this;
}

Path& Path::save() {
	_stack.push_back({_ctm, _style});

	return *this;
}

Path& Path::restore() {
	if(_stack.empty()) return *this;

	_ctm = _stack.back().ctm;
	_style = _stack.back().style;
	_stack.pop_back();

	return *this;
}

Path& Path::translate(slug_t tx, slug_t ty) {
	requireFinite("translate", {tx, ty});
	_ctm = _ctm.then({1, 0, 0, 1, tx, ty});

	return *this;
}

Path& Path::rotate(double radians) {
	requireFinite("rotate", {radians});

	const double c = std::cos(radians);
	const double s = std::sin(radians);

	_ctm = _ctm.then({c, s, -s, c, 0, 0});

	return *this;
}

Path& Path::scale(slug_t sx, slug_t sy) {
	requireFinite("scale", {sx, sy});
	_ctm = _ctm.then({sx, 0, 0, sy, 0, 0});

	return *this;
}

Path& Path::setTransform(const Matrix& m) {
	requireFinite("setTransform", {m.xx, m.yx, m.xy, m.yy, m.x0, m.y0});
	_ctm = {m.xx, m.yx, m.xy, m.yy, m.x0, m.y0};

	return *this;
}

Path& Path::resetTransform() {
	_ctm = {};

	return *this;
}

Matrix Path::getTransform() const {
	return {cv(_ctm.xx), cv(_ctm.yx), cv(_ctm.xy), cv(_ctm.yy), cv(_ctm.x0), cv(_ctm.y0)};
}

Path& Path::setLineCap(LineCap cap) {
	_style.cap = cap;

	return *this;
}

Path& Path::setLineJoin(LineJoin join) {
	_style.join = join;

	return *this;
}

Path& Path::setMiterLimit(slug_t limit) {
	if(!std::isfinite(limit) || limit <= 0)
		throw std::invalid_argument("Path::setMiterLimit: the limit " + std::to_string(limit) + " must be finite and > 0");

	_style.miterLimit = limit;

	return *this;
}

bool Path::strokePath(slug_t width, bool cw) {
	if(!std::isfinite(width) || width <= 0)
		throw std::invalid_argument("Path::strokePath: the width " + std::to_string(width) + " must be finite and > 0");

	const double unitScale = std::sqrt(std::fabs(_ctm.xx * _ctm.yy - _ctm.xy * _ctm.yx));

	if(!(unitScale > 0) || !std::isfinite(unitScale))
		throw std::invalid_argument("Path::strokePath: the current transform is singular");

	const double fullWidth = double(width) * unitScale;
	std::vector<SubPath> result;
	bool drew = false;

	for(const SubPath& sub : _subPaths) {
		if(sub.outline) {
			result.push_back(sub);
			continue;
		}

		for(SubPath& contour : strokeOutline(sub, 0.5 * fullWidth, _style, double(STROKE_TOLERANCE) * fullWidth, cw)) {
			result.push_back(std::move(contour));
			drew = true;
		}
	}

	_subPaths = std::move(result);
	_current.reset();
	_startNewSubPath = true;
	geometryChanged();

	return drew;
}

Path& Path::addPath(const Path& other) {
	if(other.empty()) return *this;

	// A trailing point-only sub-path of ours would otherwise be extended by other's geometry.
	if(!_subPaths.empty() && _subPaths.back().segments.empty()) _subPaths.pop_back();

	_subPaths.insert(_subPaths.end(), other._subPaths.begin(), other._subPaths.end());
	_current = other._current;
	_startNewSubPath = other._startNewSubPath;
	geometryChanged();

	return *this;
}

Path& Path::clear() {
	_subPaths.clear();
	_current.reset();
	_startNewSubPath = true;
	geometryChanged();

	return *this;
}

bool Path::empty() const noexcept {
	return std::all_of(_subPaths.begin(), _subPaths.end(), [](const SubPath& s) { return s.segments.empty(); });
}

Curves Path::toCurves(slug_t scale) const {
	Curves curves;
	const double s = scale;

	for(const SubPath& sub : _subPaths) {
		if(sub.segments.empty()) continue;

		const auto emit = [&](const PathSegment& segment) {
			const PathPoint* p = segment.points;
			const slug_t ax = em(p[0].x, s), ay = em(p[0].y, s);

			if(segment.kind == PathSegment::Kind::Cubic) {
				double minX = p[0].x, maxX = p[0].x, minY = p[0].y, maxY = p[0].y;

				for(int i = 1; i < 4; i++) {
					minX = std::min(minX, p[i].x);
					maxX = std::max(maxX, p[i].x);
					minY = std::min(minY, p[i].y);
					maxY = std::max(maxY, p[i].y);
				}

				const double size = std::max(maxX - minX, maxY - minY) * std::fabs(s);

				if(size == 0) return;

				appendCubicAsQuadratics(curves, p[0].x * s, p[0].y * s, p[1].x * s, p[1].y * s, p[2].x * s, p[2].y * s,
					p[3].x * s, p[3].y * s, double(CUBIC_RELATIVE_TOLERANCE) * size);

				return;
			}

			const PathPoint& end = segment.end();
			const slug_t bx = em(end.x, s), by = em(end.y, s);
			const bool quadratic = segment.kind == PathSegment::Kind::Quadratic;
			const slug_t mx = quadratic ? em(p[1].x, s) : em(0.5 * (p[0].x + end.x), s);
			const slug_t my = quadratic ? em(p[1].y, s) : em(0.5 * (p[0].y + end.y), s);

			if(ax == bx && ay == by && ax == mx && ay == my) return;

			curves.push_back({ax, ay, mx, my, bx, by});
		};

		for(const PathSegment& segment : sub.segments) emit(segment);

		// Each segment starts at the previous end's double, so rounding joins the curves exactly;
		// only a segment whose points all round to one point is dropped, which leaves no gap.
		if(sub.segments.back().end() != sub.start) emit(line(sub.segments.back().end(), sub.start));
	}

	return curves;
}

} // namespace slughorn::canvas
