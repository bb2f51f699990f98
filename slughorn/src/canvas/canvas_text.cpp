// Canvas text placement: UTF-8 runs of atlas glyphs, anchored and aligned in baked space.

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "slughorn/canvas.hpp"
#include "slughorn/text_layout.hpp"
#include "slughorn/utf8.hpp"

namespace slughorn::canvas {

namespace {

// The codepoints of a UTF-8 string; throws naming the verb and the first malformed byte.
std::vector<uint32_t> decodeUtf8(std::string_view text, const char* verb) {
	Utf8Decoding decoding = tryDecodeUtf8(text);

	if(decoding.malformedAt)
		throw std::invalid_argument(std::string("Canvas::") + verb + ": invalid UTF-8 at byte " + std::to_string(*decoding.malformedAt));

	return std::move(decoding.codepoints);
}

// The layout's shaper over atlas glyphs keyed by codepoint: one glyph per codepoint at its
// shape's advance (MISSING_GLYPH_ADVANCE without one), a right-to-left run reversed. The atlas
// has no script data: runs split by direction only.
class AtlasShaper: public text::Shaper {
public:
	explicit AtlasShaper(const Atlas& atlas): _atlas(atlas) {}

	uint32_t script(uint32_t) const override { return text::SCRIPT_COMMON; }

	std::vector<text::ShapedGlyph> shape(std::string_view context, const text::Run& run) const override {
		std::vector<text::ShapedGlyph> glyphs;
		std::size_t at = run.begin;

		for(const uint32_t codepoint : slughorn::decodeUtf8(context.substr(run.begin, run.end - run.begin))) {
			const Shape* shape = _atlas.getShape(Key(codepoint));

			glyphs.push_back({codepoint, uint32_t(at), double(shape ? shape->advance : MISSING_GLYPH_ADVANCE), 0, 0, 0, 0});
			at += utf8Length(codepoint);
		}

		if(run.direction == text::Direction::RightToLeft) std::reverse(glyphs.begin(), glyphs.end());

		return glyphs;
	}

private:
	const Atlas& _atlas;
};

} // namespace

double textAnchorRise(const FontMetrics& metrics, TextAnchorY anchorY) {
	switch(anchorY) {
	case TextAnchorY::Baseline: return 0;
	case TextAnchorY::CapCenter: return 0.5 * double(metrics.capHeightRatio);
	case TextAnchorY::CapTop: return double(metrics.capHeightRatio);
	case TextAnchorY::XCenter: return 0.5 * double(metrics.xHeightRatio);
	}

	return 0;
}

double textAlignShift(double advance, TextAlignX alignX) {
	switch(alignX) {
	case TextAlignX::Left: return 0;
	case TextAlignX::Center: return 0.5 * advance;
	case TextAlignX::Right: return advance;
	}

	return 0;
}

Canvas::GlyphRun Canvas::layoutText(std::string_view text, slug_t fontSize, slug_t x, slug_t y,
	const FontMetrics& metrics, TextAnchorY anchorY, TextAlignX alignX, const char* verb) const {
	if(!std::isfinite(fontSize) || !(fontSize > 0))
		throw std::invalid_argument(std::string("Canvas::") + verb + ": the font size " + std::to_string(fontSize) + " must be finite and > 0");

	if(!std::isfinite(x) || !std::isfinite(y))
		throw std::invalid_argument(std::string("Canvas::") + verb + ": non-finite position");

	const Path::Affine& ctm = _path._ctm;
	const double unitScale = std::sqrt(std::fabs(ctm.xx * ctm.yy - ctm.xy * ctm.yx));

	if(!(unitScale > 0)) throw std::invalid_argument(std::string("Canvas::") + verb + ": the current transform is singular");

	decodeUtf8(text, verb);

	GlyphRun run;
	const PathPoint anchor = ctm.apply(x, y);
	text::LayoutOptions options;

	run.size = double(fontSize) * unitScale;
	options.lineHeight = double(metrics.lineHeightRatio());
	options.align = alignX;

	const double baselineY = anchor.y - textAnchorRise(metrics, anchorY) * run.size;

	for(const text::Line& line : text::layout(text, AtlasShaper(_atlas), options).lines) {
		for(const text::PlacedGlyph& g : line.glyphs) run.glyphs.push_back({g.glyphIndex, anchor.x + g.x * run.size, baselineY + g.y * run.size});
	}

	return run;
}

Canvas& Canvas::text(std::string_view text, slug_t fontSize, slug_t x, slug_t y, Color color,
	const FontMetrics& metrics, TextAnchorY anchorY, TextAlignX alignX) {
	const GlyphRun run = layoutText(text, fontSize, x, y, metrics, anchorY, alignX, "text");

	for(const GlyphRun::Glyph& g : run.glyphs) {
		const Shape* shape = _atlas.getShape(Key(g.codepoint));

		if(shape && !shape->empty()) {
			Layer layer;

			layer.key = Key(g.codepoint);
			layer.color = color;
			layer.scale = cv(run.size);
			layer.transform = {cv(g.x + double(shape->originX) * run.size), cv(g.y + double(shape->originY) * run.size), 0};
			_composite.layers.push_back(layer);
		}
	}

	return *this;
}

Layer Canvas::strokeText(std::string_view text, slug_t fontSize, slug_t x, slug_t y, slug_t width, Color color,
	const FontMetrics& metrics, TextAnchorY anchorY, TextAlignX alignX) {
	if(!std::isfinite(width) || !(width > 0))
		throw std::invalid_argument("Canvas::strokeText: the width " + std::to_string(width) + " must be finite and > 0");

	const GlyphRun run = layoutText(text, fontSize, x, y, metrics, anchorY, alignX, "strokeText");
	const double unitScale = run.size / double(fontSize);
	Path outlines;

	for(const GlyphRun::Glyph& g : run.glyphs) {
		const Shape* shape = _atlas.getShape(Key(g.codepoint));

		if(shape) {
			const auto place = [&](slug_t ex, slug_t ey) {
				return PathPoint{g.x + (double(shape->originX) + ex) * run.size, g.y + (double(shape->originY) + ey) * run.size};
			};

			for(const Curves& contour : _atlas.getShapeContours(Key(g.codepoint))) {
				SubPath sub;

				sub.start = place(contour.front().x1, contour.front().y1);
				sub.closed = true;

				for(const Curve& c : contour) {
					PathSegment s;

					s.kind = PathSegment::Kind::Quadratic;
					s.points[0] = sub.segments.empty() ? sub.start : sub.segments.back().end();
					s.points[1] = place(c.x2, c.y2);
					s.points[2] = place(c.x3, c.y3);
					sub.segments.push_back(s);
				}

				outlines._subPaths.push_back(std::move(sub));
			}
		}
	}

	if(outlines.empty()) throw std::logic_error("Canvas::strokeText: no glyph of the text has an outline in the atlas");

	outlines._style = _path._style;

	outlines.strokePath(cv(double(width) * unitScale));

	return commitLayer(outlines, std::nullopt, 1, {}, FillRule::NonZero, "strokeText", color, nullptr);
}

} // namespace slughorn::canvas
