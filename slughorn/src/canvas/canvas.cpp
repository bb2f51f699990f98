// Canvas: the implicit path, commit verbs, composite management and band placement.

#include <cmath>
#include <stdexcept>

#include "slughorn/canvas.hpp"

namespace slughorn::canvas {

namespace {

std::string quoted(const Key& key) {
	return "'" + key.str() + "'";
}

} // namespace

Canvas::Canvas(Atlas& atlas, KeyIterator keys): _atlas(atlas), _keys(std::move(keys)) {}

Canvas& Canvas::beginPath() { _path.clear(); return *this; }
Canvas& Canvas::moveTo(slug_t x, slug_t y) { _path.moveTo(x, y); return *this; }
Canvas& Canvas::lineTo(slug_t x, slug_t y) { _path.lineTo(x, y); return *this; }
Canvas& Canvas::quadTo(slug_t cx, slug_t cy, slug_t x, slug_t y) { _path.quadTo(cx, cy, x, y); return *this; }

Canvas& Canvas::bezierTo(slug_t c1x, slug_t c1y, slug_t c2x, slug_t c2y, slug_t x, slug_t y) {
	_path.bezierTo(c1x, c1y, c2x, c2y, x, y);
	return *this;
}

Canvas& Canvas::closePath() { _path.closePath(); return *this; }
Canvas& Canvas::rect(slug_t x, slug_t y, slug_t w, slug_t h) { _path.rect(x, y, w, h); return *this; }

Canvas& Canvas::roundedRect(slug_t x, slug_t y, slug_t w, slug_t h, slug_t r) {
	_path.roundedRect(x, y, w, h, r);
	return *this;
}

Canvas& Canvas::circle(slug_t cx, slug_t cy, slug_t r) { _path.circle(cx, cy, r); return *this; }
Canvas& Canvas::ellipse(slug_t cx, slug_t cy, slug_t rx, slug_t ry) { _path.ellipse(cx, cy, rx, ry); return *this; }

Canvas& Canvas::arc(slug_t cx, slug_t cy, slug_t r, double startAngle, double endAngle, bool ccw) {
	_path.arc(cx, cy, r, startAngle, endAngle, ccw);
	return *this;
}

Canvas& Canvas::arcTo(slug_t x1, slug_t y1, slug_t x2, slug_t y2, slug_t r) {
	_path.arcTo(x1, y1, x2, y2, r);
	return *this;
}

Canvas& Canvas::save() { _path.save(); return *this; }
Canvas& Canvas::restore() { _path.restore(); return *this; }
Canvas& Canvas::translate(slug_t tx, slug_t ty) { _path.translate(tx, ty); return *this; }
Canvas& Canvas::rotate(double radians) { _path.rotate(radians); return *this; }
Canvas& Canvas::scale(slug_t sx, slug_t sy) { _path.scale(sx, sy); return *this; }
Canvas& Canvas::setTransform(const Matrix& m) { _path.setTransform(m); return *this; }
Canvas& Canvas::resetTransform() { _path.resetTransform(); return *this; }
Canvas& Canvas::setLineCap(LineCap cap) { _path.setLineCap(cap); return *this; }
Canvas& Canvas::setLineJoin(LineJoin join) { _path.setLineJoin(join); return *this; }
Canvas& Canvas::setMiterLimit(slug_t limit) { _path.setMiterLimit(limit); return *this; }
Canvas& Canvas::addPath(const Path& other) { _path.addPath(other); return *this; }

bool Canvas::strokePath(slug_t width, bool cw) {
	return _path.strokePath(width, cw);
}

Canvas& Canvas::setFillRule(FillRule rule) {
	_fillRule = rule;
	return *this;
}

Canvas& Canvas::setSplitStrategy(Atlas::SplitStrategy strategy) {
	_splitStrategy = std::move(strategy);
	return *this;
}

Canvas& Canvas::setSplits(std::vector<slug_t> splitsX, std::vector<slug_t> splitsY) {
	_splitsX = std::move(splitsX);
	_splitsY = std::move(splitsY);
	return *this;
}

Canvas& Canvas::clearSplits() {
	_splitStrategy = {};
	_splitsX.clear();
	_splitsY.clear();
	return *this;
}

Key Canvas::nextShapeKey() {
	Key key = _keys.next();

	while(_atlas.getShape(key)) key = _keys.next();

	return key;
}

std::optional<std::pair<Key, Transform>> Canvas::commitShape(const Path& path, std::optional<Key> key, slug_t scale,
	const Origin& origin, FillRule rule, const char* verb) {
	if(!std::isfinite(scale) || !(scale > 0)) {
		throw std::invalid_argument(std::string("Canvas::") + verb + ": the scale " + std::to_string(scale) +
			" must be finite and > 0");
	}

	Atlas::ShapeInfo info;

	info.curves = path.toCurves(scale);

	if(info.curves.empty()) throw std::logic_error(std::string("Canvas::") + verb + ": the path has no geometry to commit");

	info.fillRule = rule;
	info.origin = origin;

	if(origin.type == Origin::Type::Explicit) {
		const PathPoint pivot = _path._ctm.apply(origin.x, origin.y);

		info.origin = Origin(cv(pivot.x * double(scale)), cv(pivot.y * double(scale)));
	}

	if(!_splitsX.empty() || !_splitsY.empty()) {
		info.splitsX = _splitsX;
		info.splitsY = _splitsY;
	}

	else if(_splitStrategy) std::tie(info.splitsX, info.splitsY) = _splitStrategy(info.curves);

	const Key name = key ? *key : nextShapeKey();
	const std::optional<Transform> transform = _atlas.addShape(name, std::move(info));

	if(!transform) return std::nullopt;

	return std::pair{name, *transform};
}

Layer Canvas::commitLayer(const Path& path, std::optional<Key> key, slug_t scale, const Origin& origin, FillRule rule,
	const char* verb, Color color, const GradientHandle* gradient) {
	const auto shape = commitShape(path, key, scale, origin, rule, verb);

	if(!shape) {
		throw std::invalid_argument(std::string("Canvas::") + verb + ": shape " + quoted(*key) +
			" is already in the atlas");
	}

	Layer layer;

	layer.key = shape->first;
	layer.transform = shape->second;
	layer.color = color;
	// The gradient follows the curves into the shape's em space (scaled, shifted to its origin).
	layer.gradientId = gradient ? gradientFor(*gradient, scale, shape->second) : 0;
	_composite.layers.push_back(layer);

	return layer;
}

Layer Canvas::fill(Color color, slug_t scale, Origin origin) {
	return commitLayer(_path, std::nullopt, scale, origin, _fillRule, "fill", color, nullptr);
}

Layer Canvas::fill(Color color, slug_t scale, Key key, Origin origin) {
	return commitLayer(_path, std::move(key), scale, origin, _fillRule, "fill", color, nullptr);
}

Layer Canvas::fill(const Path& path, Color color, slug_t scale, Origin origin) {
	return commitLayer(path, std::nullopt, scale, origin, _fillRule, "fill", color, nullptr);
}

Layer Canvas::fill(const Path& path, Color color, slug_t scale, Key key, Origin origin) {
	return commitLayer(path, std::move(key), scale, origin, _fillRule, "fill", color, nullptr);
}

Layer Canvas::stroke(slug_t width, Color color, slug_t scale, Origin origin) {
	_path.strokePath(width);
	return commitLayer(_path, std::nullopt, scale, origin, FillRule::NonZero, "stroke", color, nullptr);
}

Layer Canvas::stroke(slug_t width, Color color, slug_t scale, Key key, Origin origin) {
	_path.strokePath(width);
	return commitLayer(_path, std::move(key), scale, origin, FillRule::NonZero, "stroke", color, nullptr);
}

Layer Canvas::stroke(const Path& path, slug_t width, Color color, slug_t scale, Origin origin) {
	Path outline = path;

	outline.strokePath(width);
	return commitLayer(outline, std::nullopt, scale, origin, FillRule::NonZero, "stroke", color, nullptr);
}

Layer Canvas::stroke(const Path& path, slug_t width, Color color, slug_t scale, Key key, Origin origin) {
	Path outline = path;

	outline.strokePath(width);
	return commitLayer(outline, std::move(key), scale, origin, FillRule::NonZero, "stroke", color, nullptr);
}

Layer Canvas::fillGradient(const GradientHandle& gradient, slug_t scale, Origin origin) {
	return commitLayer(_path, std::nullopt, scale, origin, _fillRule, "fillGradient", {1, 1, 1, 1}, &gradient);
}

Layer Canvas::fillGradient(const GradientHandle& gradient, slug_t scale, Key key, Origin origin) {
	return commitLayer(_path, std::move(key), scale, origin, _fillRule, "fillGradient", {1, 1, 1, 1}, &gradient);
}

Layer Canvas::fillGradient(const Path& path, const GradientHandle& gradient, slug_t scale, Origin origin) {
	return commitLayer(path, std::nullopt, scale, origin, _fillRule, "fillGradient", {1, 1, 1, 1}, &gradient);
}

Layer Canvas::fillGradient(const Path& path, const GradientHandle& gradient, slug_t scale, Key key, Origin origin) {
	return commitLayer(path, std::move(key), scale, origin, _fillRule, "fillGradient", {1, 1, 1, 1}, &gradient);
}

Layer Canvas::strokeGradient(slug_t width, const GradientHandle& gradient, slug_t scale, Origin origin) {
	_path.strokePath(width);
	return commitLayer(_path, std::nullopt, scale, origin, FillRule::NonZero, "strokeGradient", {1, 1, 1, 1}, &gradient);
}

Layer Canvas::strokeGradient(slug_t width, const GradientHandle& gradient, slug_t scale, Key key, Origin origin) {
	_path.strokePath(width);
	return commitLayer(_path, std::move(key), scale, origin, FillRule::NonZero, "strokeGradient", {1, 1, 1, 1}, &gradient);
}

Layer Canvas::strokeGradient(const Path& path, slug_t width, const GradientHandle& gradient, slug_t scale, Origin origin) {
	Path outline = path;

	outline.strokePath(width);
	return commitLayer(outline, std::nullopt, scale, origin, FillRule::NonZero, "strokeGradient", {1, 1, 1, 1}, &gradient);
}

Layer Canvas::strokeGradient(const Path& path, slug_t width, const GradientHandle& gradient, slug_t scale, Key key,
	Origin origin) {
	Path outline = path;

	outline.strokePath(width);
	return commitLayer(outline, std::move(key), scale, origin, FillRule::NonZero, "strokeGradient", {1, 1, 1, 1}, &gradient);
}

bool Canvas::defineShape(Key key, slug_t scale, Origin origin) {
	return commitShape(_path, std::move(key), scale, origin, _fillRule, "defineShape").has_value();
}

bool Canvas::defineShape(const Path& path, Key key, slug_t scale, Origin origin) {
	return commitShape(path, std::move(key), scale, origin, _fillRule, "defineShape").has_value();
}

Canvas& Canvas::beginComposite() {
	_composite = {};
	_path.clear();
	return *this;
}

Canvas& Canvas::setAdvance(slug_t advance) {
	if(!std::isfinite(advance)) throw std::invalid_argument("Canvas::setAdvance: non-finite advance");

	_composite.advance = advance;
	return *this;
}

CompositeShape Canvas::finalize() {
	CompositeShape composite = std::move(_composite);

	beginComposite();
	return composite;
}

CompositeShape Canvas::finalize(Key key) {
	if(_atlas.getComposite(key))
		throw std::invalid_argument("Canvas::finalize: composite " + quoted(key) + " is already in the atlas");

	CompositeShape composite = std::move(_composite);

	_atlas.addComposite(key, composite);
	beginComposite();
	return composite;
}

} // namespace slughorn::canvas
