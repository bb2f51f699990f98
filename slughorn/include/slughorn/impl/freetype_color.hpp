#pragma once

// The implementation of slughorn/freetype_color.hpp: compiled into the library, or into one translation
// unit of a program that defines SLUGHORN_FREETYPE_IMPLEMENTATION before including slughorn/freetype_color.hpp.

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <optional>
#include <stdexcept>

#include FT_TRUETYPE_TAGS_H

#include "../detail/colr_table.hpp"
#include "../gradient.hpp"
#include "../matrix.hpp"

namespace slughorn::freetype {

namespace {

constexpr uint16_t FOREGROUND_PALETTE_INDEX = 0xFFFF;
constexpr Color FOREGROUND_COLOR{0, 0, 0, 1};
constexpr Color NO_PALETTE_COLOR{1, 1, 1, 1};

using Point = colr::Affine::Point;

Matrix toMatrix(const colr::Affine& a) { return {cv(a.xx), cv(a.yx), cv(a.xy), cv(a.yy), cv(a.dx), cv(a.dy)}; }

// An em-space box.
struct EmBox {
	double minX, minY, maxX, maxY;

	std::array<Point, 4> corners() const { return {{{minX, minY}, {maxX, minY}, {maxX, maxY}, {minX, maxY}}}; }
};

// A color line stop, premultiplied, as the gradient ramp interpolates.
struct LineStop {
	double t, r, g, b, a;
};

// A color line with its colors resolved, stops sorted.
struct ResolvedLine {
	std::vector<LineStop> stops;
	colr::Extend extend = colr::Extend::Pad;

	// The color at `position`, extend mode applied; `fromBelow` takes the limit from below where
	// a repeated line jumps (a period boundary).
	LineStop at(double position, bool fromBelow = false) const {
		const double first = stops.front().t, last = stops.back().t, period = last - first;
		double t = position;

		if(period > 0 && extend != colr::Extend::Pad) {
			double u = (t - first) / period;
			double k = std::floor(u);
			u -= k;

			if(fromBelow && u == 0) {
				k -= 1;
				u = 1;
			}

			if(extend == colr::Extend::Reflect && std::fmod(std::fabs(k), 2.0) == 1.0) u = 1 - u;

			t = first + u * period;
		}

		const LineStop& front = stops.front();
		const LineStop& back = stops.back();

		if(t <= first) return {position, front.r, front.g, front.b, front.a};
		if(t >= last) return {position, back.r, back.g, back.b, back.a};

		const auto hi = std::upper_bound(stops.begin(), stops.end(), t, [](double v, const LineStop& s) { return v < s.t; });
		const LineStop& a = *(hi - 1);
		const LineStop& b = *hi;
		const double f = (t - a.t) / (b.t - a.t);

		return {position, a.r + (b.r - a.r) * f, a.g + (b.g - a.g) * f, a.b + (b.b - a.b) * f, a.a + (b.a - a.a) * f};
	}
};

GradientStop toGradientStop(const LineStop& s, double t) {
	// Un-premultiply (a transparent stop keeps black; its color never shows).
	const double inv = s.a > 0 ? 1.0 / s.a : 0.0;
	const auto unit = [](double v) { return cv(std::clamp(v, 0.0, 1.0)); };

	return {unit(t), {unit(s.r * inv), unit(s.g * inv), unit(s.b * inv), unit(s.a)}};
}

// One flattened layer: its outline in em-space and how it is filled.
struct ColorLayer {
	Curves curves;
	FillRule fillRule = FillRule::NonZero;
	Color color = NO_PALETTE_COLOR;
	std::optional<GradientInfo> gradient;
};

// What every glyph of one loader call shares: the face, its palette and its COLR table.
struct ColorFont {
	FT_Face face;
	const FT_Color* palette;
	FT_UShort paletteSize = 0;
	std::optional<colr::Table> table;

	ColorFont(FT_Face f, const FT_Color* p, const LoadConfig& config): face(f), palette(p) {
		FT_Palette_Data data{};

		if(palette && FT_Palette_Data_Get(face, &data) == 0) paletteSize = data.num_palette_entries;

		FT_ULong length = 0;

		if(FT_Load_Sfnt_Table(face, TTAG_COLR, 0, nullptr, &length) != 0 || length == 0) return;

		std::vector<uint8_t> bytes(length);

		if(FT_Load_Sfnt_Table(face, TTAG_COLR, 0, bytes.data(), &length) != 0) return;

		try {
			table.emplace(std::move(bytes));
		} catch(const std::runtime_error& e) {
			report(config, LOG_WARN, fontName(face) + ": " + e.what() + "; only COLRv0 glyphs are read");
		}
	}
};

// Walks one color glyph's paint graph (or COLRv0 layers) into ColorLayers.
class ColorGlyphReader {
public:
	ColorGlyphReader(const ColorFont& font, const LoadConfig& config, std::string label):
		_font(font), _config(config), _label(std::move(label)), _unitsPerEm(static_cast<double>(font.face->units_per_EM)) {}

	// COLRv1 first, then COLRv0; false when the glyph has neither. Malformed COLR data throws
	// std::runtime_error.
	bool read(FT_UInt glyphIndex) {
		if(_font.table && glyphIndex <= 0xFFFF) {
			if(const auto root = _font.table->rootPaint(static_cast<uint16_t>(glyphIndex))) {
				if(const auto clip = _font.table->clipBox(static_cast<uint16_t>(glyphIndex)))
					_clip = EmBox{clip->xMin / _unitsPerEm, clip->yMin / _unitsPerEm, clip->xMax / _unitsPerEm, clip->yMax / _unitsPerEm};

				_colrGlyphPath.push_back(static_cast<uint16_t>(glyphIndex));
				walk(*root, colr::Affine{}, 0);
				return true;
			}
		}

		FT_UInt layerGlyph = 0;
		FT_UInt colorIndex = 0;
		FT_LayerIterator iterator{};
		iterator.p = nullptr;
		bool any = false;

		while(FT_Get_Color_Glyph_Layer(_font.face, glyphIndex, &layerGlyph, &colorIndex, &iterator)) {
			// The first call reads the record's layer count.
			if(!any && iterator.num_layers > MAX_COLOR_GLYPH_LAYERS) tooManyLayers(std::to_string(iterator.num_layers), "COLR numLayers");

			any = true;
			addLayer(layerGlyph, colr::Affine{}, paletteColor(static_cast<uint16_t>(colorIndex), 1.0));
		}

		return any;
	}

	std::vector<ColorLayer>& layers() { return _layers; }

private:
	void warn(const std::string& message) const { report(_config, LOG_WARN, _label + ": " + message); }

	// Refuses the glyph (see MAX_COLOR_GLYPH_LAYERS): `count` layers, as `field` declares them.
	[[noreturn]] void tooManyLayers(const std::string& count, const char* field) const {
		throw std::runtime_error(fontName(_font.face) + ": the color glyph has " + count + " layers (" + field + "), more than " +
			"MAX_COLOR_GLYPH_LAYERS (" + std::to_string(MAX_COLOR_GLYPH_LAYERS) + ")");
	}

	Color paletteColor(uint16_t index, double alpha) const {
		Color c = NO_PALETTE_COLOR;

		if(index == FOREGROUND_PALETTE_INDEX) c = FOREGROUND_COLOR;
		else if(_font.palette && index < _font.paletteSize) {
			const FT_Color& p = _font.palette[index];
			c = {cv(p.red / 255.0), cv(p.green / 255.0), cv(p.blue / 255.0), cv(p.alpha / 255.0)};
		} else if(_font.palette)
			warn("palette index " + std::to_string(index) + " is beyond the palette's " + std::to_string(_font.paletteSize) +
				" entries; opaque white used");

		c.a = cv(std::clamp(static_cast<double>(c.a) * alpha, 0.0, 1.0));

		return c;
	}

	// False (logged once) when reading one more paint at `depth` would exceed a limit.
	bool mayRead(int depth) {
		const bool deep = depth > MAX_PAINT_DEPTH, many = ++_paintsRead > MAX_PAINTS_PER_GLYPH;

		if((deep || many) && !_truncated)
			warn(deep ? "the paint graph nests deeper than " + std::to_string(MAX_PAINT_DEPTH) + " paints; the rest is skipped"
					  : "the paint graph has more than " + std::to_string(MAX_PAINTS_PER_GLYPH) + " paints; the rest is skipped");

		_truncated = _truncated || deep || many;

		return !deep && !many;
	}

	void walk(uint32_t offset, const colr::Affine& placement, int depth) {
		if(!mayRead(depth)) return;

		const colr::Table& table = *_font.table;
		const colr::Paint p = table.paint(offset);

		switch(p.type) {
		case colr::Paint::Type::Transform: walk(p.child, placement * p.transform, depth + 1); break;
		case colr::Paint::Type::ColrLayers:
			for(uint32_t i = 0; i < p.numLayers; i++) walk(table.layerPaint(p.firstLayer + i), placement, depth + 1);
			break;
		case colr::Paint::Type::Glyph: paintGlyph(p, placement, depth); break;
		case colr::Paint::Type::ColrGlyph: {
			const auto root = table.rootPaint(p.glyph);

			if(!root) warn("PaintColrGlyph refers to glyph " + std::to_string(p.glyph) + ", which has no paint graph; skipped");
			else if(std::find(_colrGlyphPath.begin(), _colrGlyphPath.end(), p.glyph) != _colrGlyphPath.end())
				warn("PaintColrGlyph of glyph " + std::to_string(p.glyph) + " is a cycle; skipped");
			else {
				_colrGlyphPath.push_back(p.glyph);
				walk(*root, placement, depth + 1);
				_colrGlyphPath.pop_back();
			}
			break;
		}
		case colr::Paint::Type::Composite: paintComposite(p, placement, depth); break;
		case colr::Paint::Type::Solid:
		case colr::Paint::Type::LinearGradient:
		case colr::Paint::Type::RadialGradient:
		case colr::Paint::Type::SweepGradient:
			warn("a fill outside any PaintGlyph (an unbounded fill) cannot be represented; skipped");
			break;
		}
	}

	void paintComposite(const colr::Paint& c, const colr::Affine& placement, int depth) {
		switch(c.compositeMode) {
		case colr::CompositeMode::Clear: break;
		case colr::CompositeMode::Src: walk(c.child, placement, depth + 1); break;
		case colr::CompositeMode::Dest: walk(c.backdrop, placement, depth + 1); break;
		case colr::CompositeMode::DestOver:
			walk(c.child, placement, depth + 1);
			walk(c.backdrop, placement, depth + 1);
			break;
		default:
			if(c.compositeMode != colr::CompositeMode::SrcOver)
				warn(std::string("composite mode ") + colr::compositeModeName(c.compositeMode) +
					" cannot be represented with layers; drawn as SRC_OVER");

			walk(c.backdrop, placement, depth + 1);
			walk(c.child, placement, depth + 1);
			break;
		}
	}

	// A PaintGlyph: the outline under `placement`, filled by the first fill paint below it.
	void paintGlyph(const colr::Paint& g, const colr::Affine& placement, int depth) {
		colr::Affine fillPlacement = placement;
		uint32_t fill = g.child;

		for(int level = depth + 1; mayRead(level); level++) {
			const colr::Paint p = _font.table->paint(fill);

			switch(p.type) {
			case colr::Paint::Type::Transform:
				fillPlacement = fillPlacement * p.transform;
				fill = p.child;
				continue;
			case colr::Paint::Type::Solid: addLayer(g.glyph, placement, paletteColor(p.paletteIndex, p.alpha)); return;
			case colr::Paint::Type::LinearGradient:
			case colr::Paint::Type::RadialGradient:
			case colr::Paint::Type::SweepGradient: addLayer(g.glyph, placement, NO_PALETTE_COLOR, &p, &fillPlacement); return;
			default:
				warn("glyph " + std::to_string(g.glyph) + " clips paints with outlines of their own; they are drawn unclipped");
				walk(fill, fillPlacement, level);
				return;
			}
		}
	}

	void addLayer(FT_UInt glyphIndex, const colr::Affine& placement, Color color, const colr::Paint* gradient = nullptr,
		const colr::Affine* gradientPlacement = nullptr) {
		if(_layers.size() >= MAX_COLOR_GLYPH_LAYERS) tooManyLayers("at least " + std::to_string(_layers.size() + 1), "PaintGlyph");

		const std::string label = _label + " layer glyph " + std::to_string(glyphIndex);
		LoadedGlyph glyph{0, {}, false, GlyphBox(FT_Glyph_Metrics{}), 0};

		if(!readOutline(_font.face, glyphIndex, [&label] { return label; }, _config, glyph)) return;

		ColorLayer layer;
		layer.curves = CurveBuilder(_unitsPerEm, placement).build(glyph.commands);
		layer.fillRule = glyph.evenOdd ? FillRule::EvenOdd : FillRule::NonZero;
		layer.color = color;

		if(layer.curves.empty()) {
			report(_config, LOG_INFO, label + " has no outline; layer skipped");
			return;
		}

		const CurveExtent e = exactExtent(layer.curves);
		EmBox domain{e.minX, e.minY, e.maxX, e.maxY};

		if(_clip) {
			// Clip boxes are whole font units; layer extents are float-rounded.
			constexpr double SLACK = 1e-6;

			if(e.minX < _clip->minX - SLACK || e.minY < _clip->minY - SLACK || e.maxX > _clip->maxX + SLACK ||
				e.maxY > _clip->maxY + SLACK)
				warn("the clip box cuts layer " + std::to_string(_layers.size()) + " (" + label +
					"); layers are not cut, it is drawn whole");

			const EmBox cut{std::max(domain.minX, _clip->minX), std::max(domain.minY, _clip->minY),
				std::min(domain.maxX, _clip->maxX), std::min(domain.maxY, _clip->maxY)};

			if(cut.minX < cut.maxX && cut.minY < cut.maxY) domain = cut;
		}

		if(gradient) {
			try {
				layer.gradient = toGradient(*gradient, *gradientPlacement, domain);
			} catch(const std::invalid_argument& e) {
				warn(std::string("a gradient cannot be built (") + e.what() + "); its layer is skipped");
			}

			if(!layer.gradient) return;
		}

		_layers.push_back(std::move(layer));
	}

	std::optional<ResolvedLine> resolve(const colr::ColorLine& line) const {
		ResolvedLine result;
		result.extend = line.extend;

		for(const colr::ColorStop& stop : line.stops) {
			const Color c = paletteColor(stop.paletteIndex, stop.alpha);
			const double a = c.a;
			result.stops.push_back({stop.offset, c.r * a, c.g * a, c.b * a, a});
		}

		if(result.stops.empty()) {
			warn("a gradient has no color stops; its layer is skipped");
			return std::nullopt;
		}

		std::stable_sort(result.stops.begin(), result.stops.end(), [](const LineStop& a, const LineStop& b) { return a.t < b.t; });

		return result;
	}

	// The color line over the font's parameter range [from, to] (either order) as stops in
	// [0, 1], 0 at `from`: the stops inside the range (repeated or mirrored for those extend
	// modes) plus the colors at both ends.
	std::vector<GradientStop> resample(ResolvedLine line, double from, double to) const {
		const double first = line.stops.front().t, period = line.stops.back().t - first;

		// An end within rounding of a stop (float outlines, fixed-point font values) is that stop.
		const double snap = 1e-6 * std::max(1.0, std::fabs(to - from));

		for(const LineStop& s : line.stops) {
			if(std::fabs(from - s.t) < snap) from = s.t;
			if(std::fabs(to - s.t) < snap) to = s.t;
		}

		const double lo = std::min(from, to), hi = std::max(from, to);

		const double firstPeriod = period > 0 ? std::floor((lo - first) / period) : 0;
		const double periods = period > 0 ? std::floor((hi - first) / period) - firstPeriod : 0;

		if(line.extend != colr::Extend::Pad && !(periods < static_cast<double>(MAX_EXTEND_PERIODS))) {
			warn("a gradient repeats more than " + std::to_string(MAX_EXTEND_PERIODS) + " times over its layer; padded instead");
			line.extend = colr::Extend::Pad;
		}

		std::vector<LineStop> samples{line.at(lo)};

		if(line.extend == colr::Extend::Pad || period == 0) {
			for(const LineStop& s : line.stops)
				if(s.t > lo && s.t < hi) samples.push_back(s);
		} else {
			const std::size_t n = line.stops.size();

			for(int j = 0; j <= static_cast<int>(periods); j++) {
				const double k = firstPeriod + j;
				const bool mirrored = line.extend == colr::Extend::Reflect && std::fmod(std::fabs(k), 2.0) == 1.0;

				for(std::size_t i = 0; i < n; i++) {
					LineStop s = line.stops[mirrored ? n - 1 - i : i];
					s.t = mirrored ? first + (k + 1) * period - (s.t - first) : s.t + k * period;

					if(s.t > lo && s.t < hi) samples.push_back(s);
				}
			}
		}

		samples.push_back(line.at(hi, true));

		// Neighbouring periods of a reflected line meet in the same stop.
		samples.erase(std::unique(samples.begin(), samples.end(), [](const LineStop& a, const LineStop& b) {
			return a.t == b.t && a.r == b.r && a.g == b.g && a.b == b.b && a.a == b.a;
		}), samples.end());

		const double span = to - from;
		std::vector<GradientStop> stops;

		for(const LineStop& s : samples) stops.push_back(toGradientStop(s, span != 0 ? (s.t - from) / span : 0.0));

		// Reversed, the later of two stops at one t still wins past the edge.
		if(from > to) std::reverse(stops.begin(), stops.end());

		return stops;
	}

	// A color line's own stops over [0, 1], its first stop at 0 and its last at 1, for a gradient
	// whose geometry puts t = 0 and 1 there and whose spread is the line's extend: every period
	// exact, however many the layer shows (resample() unrolls periods into one ramp instead).
	static std::vector<GradientStop> ownStops(const ResolvedLine& line) {
		const double first = line.stops.front().t, period = line.stops.back().t - first;
		std::vector<GradientStop> stops;

		for(const LineStop& s : line.stops) stops.push_back(toGradientStop(s, (s.t - first) / period));

		return stops;
	}

	static GradientInfo::Spread spreadOf(colr::Extend extend) {
		switch(extend) {
		case colr::Extend::Repeat: return GradientInfo::Spread::Repeat;
		case colr::Extend::Reflect: return GradientInfo::Spread::Reflect;
		case colr::Extend::Pad: break;
		}

		return GradientInfo::Spread::Pad;
	}

	// The gradient of a fill paint, in the layer's em-space: `placement` maps paint space to
	// font units; `domain` is the em box the layer draws in.
	std::optional<GradientInfo> toGradient(const colr::Paint& p, const colr::Affine& placement, const EmBox& domain) const {
		const auto inverse = placement.inverse();

		if(!inverse) {
			warn("a gradient's transform is singular; its layer is skipped");
			return std::nullopt;
		}

		const auto line = resolve(p.colorLine);

		if(!line) return std::nullopt;

		const double first = line->stops.front().t, last = line->stops.back().t;

		// em -> paint space.
		const colr::Affine emToPaint = *inverse * colr::Affine::scaling(_unitsPerEm, _unitsPerEm);
		std::array<Point, 4> corners = domain.corners();

		for(Point& c : corners) c = emToPaint.apply(c);

		GradientInfo info;

		if(p.type == colr::Paint::Type::LinearGradient) {
			// The gradient runs from p0 towards p1 projected onto the normal of p0 -> p2.
			const Point n{-(p.y2 - p.y0), p.x2 - p.x0};
			const double nn = n.x * n.x + n.y * n.y;
			const double along = nn > 0 ? ((p.x1 - p.x0) * n.x + (p.y1 - p.y0) * n.y) / nn : 0;
			const Point d = nn > 0 ? Point{n.x * along, n.y * along} : Point{p.x1 - p.x0, p.y1 - p.y0};
			const double dd = d.x * d.x + d.y * d.y;

			if(dd == 0) {
				warn("a linear gradient has coincident points; its layer is skipped");
				return std::nullopt;
			}

			double lo = INFINITY, hi = -INFINITY;

			for(const Point& c : corners) {
				const double t = ((c.x - p.x0) * d.x + (c.y - p.y0) * d.y) / dd;
				lo = std::min(lo, t);
				hi = std::max(hi, t);
			}

			// A layer without width along the gradient shows one color; any span will do.
			if(!(hi > lo)) hi = lo + 1;

			// t = 0 and 1 where the line's first and last stops lie, its extend the spread; with all
			// stops at one position (a hard edge there) the line is resampled over the layer instead.
			const bool own = last > first;
			const double from = own ? first : lo, to = own ? last : hi;

			info.type = GradientInfo::Type::Linear;
			info.stops = own ? ownStops(*line) : resample(*line, lo, hi);
			info.spread = own ? spreadOf(line->extend) : GradientInfo::Spread::Pad;
			info.transform = buildLinearGradientMatrix(cv(p.x0 + from * d.x), cv(p.y0 + from * d.y), cv(p.x0 + to * d.x),
				cv(p.y0 + to * d.y)) * toMatrix(emToPaint);
		} else if(p.type == colr::Paint::Type::RadialGradient) {
			// Circles stay circles under a similarity (rotation, uniform scale, reflection).
			const colr::Affine& m = emToPaint;
			const double size = std::fabs(m.xx) + std::fabs(m.xy);
			const bool similar = std::fabs(m.xx - m.yy) + std::fabs(m.xy + m.yx) <= 1e-9 * size ||
				std::fabs(m.xx + m.yy) + std::fabs(m.xy - m.yx) <= 1e-9 * size;

			info.type = similar ? GradientInfo::Type::Radial : GradientInfo::Type::AffineRadial;

			if(p.r0 == p.r1 && p.x0 == p.x1 && p.y0 == p.y1) {
				warn("a radial gradient's two circles are the same; its layer is skipped");
				return std::nullopt;
			}

			// The circles where the line's first and last stops lie (center and radius linear in
			// the font's t): our start and end circles, the extend the spread. Exact when both
			// radii are >= 0 and the end one > 0; else drawn around c1 below.
			const auto centerAt = [&](double t) { return Point{p.x0 + t * (p.x1 - p.x0), p.y0 + t * (p.y1 - p.y0)}; };
			const auto radiusAt = [&](double t) { return p.r0 + t * (p.r1 - p.r0); };
			const Point start = centerAt(first), end = centerAt(last);
			const double startRadius = radiusAt(first), endRadius = radiusAt(last);

			if(last > first && startRadius >= 0 && endRadius > 0) {
				info.stops = ownStops(*line);
				info.spread = spreadOf(line->extend);
				info.innerRadius = cv(startRadius / endRadius);
				info.focalX = cv((start.x - end.x) / endRadius);
				info.focalY = cv((start.y - end.y) / endRadius);
				info.transform = buildRadialGradientMatrix(cv(end.x), cv(end.y), cv(endRadius)) * toMatrix(emToPaint);
			} else {
				if(p.x0 != p.x1 || p.y0 != p.y1)
					warn("a radial gradient's circles are not concentric and its color line reaches a negative radius, which cannot be represented; drawn around c1");

				if(p.r0 == p.r1) {
					warn("a radial gradient has equal radii; its layer is skipped");
					return std::nullopt;
				}

				double reach = 0;

				for(const Point& c : corners) reach = std::max(reach, std::hypot(c.x - p.x1, c.y - p.y1));

				if(!(reach > 0)) reach = 1;

				// t' = distance / reach here, so the font's t = (distance - r0) / (r1 - r0) runs over:
				info.stops = resample(*line, -p.r0 / (p.r1 - p.r0), (reach - p.r0) / (p.r1 - p.r0));
				info.transform = buildRadialGradientMatrix(cv(p.x1), cv(p.y1), cv(reach)) * toMatrix(emToPaint);
			}
		} else {
			if(p.startAngle == p.endAngle) {
				warn("a sweep gradient has equal start and end angles; its layer is skipped");
				return std::nullopt;
			}

			// One full turn from +x with |det| = 1 (t' = angle / 2 pi), so the font's t runs over:
			const double turn = 2 * std::numbers::pi;
			info.type = GradientInfo::Type::Sweep;
			info.stops = resample(*line, -p.startAngle / (p.endAngle - p.startAngle), (turn - p.startAngle) / (p.endAngle - p.startAngle));

			const colr::Affine centered = colr::Affine::translation(-p.x0, -p.y0) * emToPaint;
			const double k = 1 / std::sqrt(std::fabs(centered.xx * centered.yy - centered.xy * centered.yx));
			info.transform = toMatrix(colr::Affine::scaling(k, k) * centered);
		}

		if(const std::string problem = validateGradient(info); !problem.empty()) {
			warn("a gradient cannot be used (" + problem + "); its layer is skipped");
			return std::nullopt;
		}

		return info;
	}

	const ColorFont& _font;
	const LoadConfig& _config;
	std::string _label;
	double _unitsPerEm;
	std::optional<EmBox> _clip;
	std::vector<ColorLayer> _layers;
	// The color glyphs being expanded (root first), to detect PaintColrGlyph cycles.
	std::vector<uint16_t> _colrGlyphPath;
	std::size_t _paintsRead = 0;
	bool _truncated = false;
};

// The color glyph of glyph `index` under `key`; `quiet` leaves a glyph without color layers
// unlogged (its caller loads the outline instead).
bool loadColorGlyphAt(const ColorFont& font, FT_UInt index, const Key& key, Atlas& atlas, CompositeShape& composite, const LoadConfig& config, bool quiet) {
	const FT_Face face = font.face;
	const std::string label = key.str();

	if(const CompositeShape* existing = atlas.getComposite(key)) {
		report(config, LOG_INFO, label + " is already loaded; skipped");
		composite = *existing;
		return false;
	}

	if(!FT_IS_SCALABLE(face) || face->units_per_EM == 0) {
		report(config, LOG_WARN, fontName(face) + " has no scalable outlines; " + label + " skipped");
		return false;
	}

	ColorGlyphReader reader(font, config, label);

	try {
		if(!reader.read(index)) {
			if(!quiet) report(config, LOG_NOTICE, fontName(face) + " has no color glyph for " + label + "; skipped");
			return false;
		}
	} catch(const std::runtime_error& e) {
		report(config, LOG_WARN, label + ": " + e.what() + "; skipped");
		return false;
	}

	if(reader.layers().empty()) {
		report(config, LOG_WARN, label + ": no layer of the color glyph could be represented; skipped");
		return false;
	}

	FT_Fixed advance = 0;
	FT_Get_Advance(face, index, OUTLINE_LOAD_FLAGS, &advance);

	CompositeShape result;
	result.advance = cv(static_cast<double>(advance) / static_cast<double>(face->units_per_EM));

	for(ColorLayer& colorLayer : reader.layers()) {
		const Key layerKey(label + "/" + std::to_string(result.layers.size()));

		Atlas::ShapeInfo info;
		info.curves = std::move(colorLayer.curves);
		info.autoMetrics = false;
		info.fillRule = colorLayer.fillRule;

		if(config.strategy) std::tie(info.splitsX, info.splitsY) = config.strategy(info.curves);

		atlas.addShape(layerKey, std::move(info));

		Layer layer;
		layer.key = layerKey;
		layer.color = colorLayer.color;

		if(colorLayer.gradient) layer.gradientId = atlas.addGradient(std::move(*colorLayer.gradient));

		result.layers.push_back(layer);
	}

	atlas.addComposite(key, result);
	composite = std::move(result);

	return true;
}

bool loadColorGlyphOf(const ColorFont& font, uint32_t codepoint, Atlas& atlas, CompositeShape& composite, const LoadConfig& config) {
	const Key key(codepoint);

	if(atlas.getComposite(key)) return loadColorGlyphAt(font, 0, key, atlas, composite, config, false);

	const FT_UInt index = FT_Get_Char_Index(font.face, codepoint);

	if(index == 0) {
		report(config, LOG_NOTICE, fontName(font.face) + " has no glyph for " + key.str() + "; skipped");
		return false;
	}

	return loadColorGlyphAt(font, index, key, atlas, composite, config, false);
}

} // namespace

bool loadColorGlyph(FT_Face face, uint32_t codepoint, const FT_Color* palette, Atlas& atlas,
	CompositeShape& composite, const LoadConfig& config) {
	requireFace(face);

	return loadColorGlyphOf(ColorFont(face, palette, config), codepoint, atlas, composite, config);
}

std::size_t loadColorGlyphs(FT_Face face, const std::vector<uint32_t>& codepoints, const FT_Color* palette,
	Atlas& atlas, std::map<uint32_t, CompositeShape>& composites, const LoadConfig& config) {
	requireFace(face);

	const ColorFont font(face, palette, config);
	std::size_t added = 0;

	for(const uint32_t codepoint : codepoints) {
		CompositeShape composite;

		if(loadColorGlyphOf(font, codepoint, atlas, composite, config)) added++;

		if(!composite.empty()) composites[codepoint] = std::move(composite);
	}

	return added;
}

std::size_t loadColorGlyphIndices(FT_Face face, const std::vector<IndexedGlyph>& glyphs, const FT_Color* palette, Atlas& atlas,
	std::vector<IndexedGlyph>* uncolored, const LoadConfig& config) {
	requireFace(face);

	const ColorFont font(face, palette, config);
	std::size_t added = 0;

	for(const IndexedGlyph& glyph : glyphs) {
		CompositeShape composite;

		if(loadColorGlyphAt(font, glyph.glyphIndex, glyph.key, atlas, composite, config, true)) added++;
		else if(composite.empty() && uncolored) uncolored->push_back(glyph);
	}

	return added;
}

std::size_t loadEmojiFont(const std::string& path, const std::vector<uint32_t>& codepoints, Atlas& atlas,
	std::map<uint32_t, CompositeShape>& composites, const LoadConfig& config) {
	const FontFile font(path);
	FT_Color* palette = nullptr;
	FT_Palette_Data data{};

	if(FT_Palette_Data_Get(font.face(), &data) == 0 && data.num_palettes > 0) FT_Palette_Select(font.face(), 0, &palette);

	return loadColorGlyphs(font.face(), codepoints, palette, atlas, composites, config);
}

} // namespace slughorn::freetype
