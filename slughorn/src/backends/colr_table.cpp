#include "slughorn/detail/colr_table.hpp"

#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace slughorn::colr {

namespace {

constexpr double F2DOT14_ONE = 16384.0;
constexpr double FIXED_ONE = 65536.0;

// Sizes in bytes of the records the reader steps over.
constexpr uint32_t HEADER_V1_SIZE = 34;
constexpr uint32_t BASE_GLYPH_PAINT_RECORD_SIZE = 6;
constexpr uint32_t CLIP_RECORD_SIZE = 7;
constexpr uint32_t COLOR_STOP_SIZE = 6;
constexpr uint32_t VAR_COLOR_STOP_SIZE = 10;

[[noreturn]] void fail(const std::string& what) { throw std::runtime_error("COLR table: " + what); }

// Big-endian reads at absolute offsets, each checked against the table size.
class Reader {
public:
	explicit Reader(const std::vector<uint8_t>& bytes): _bytes(bytes) {}

	uint32_t unsignedAt(uint32_t offset, uint32_t size, const char* what) const {
		if(uint64_t(offset) + size > _bytes.size())
			fail(std::string(what) + " at byte " + std::to_string(offset) + " is beyond the table's " +
				std::to_string(_bytes.size()) + " bytes");

		uint32_t value = 0;

		for(uint32_t i = 0; i < size; i++) value = value << 8 | _bytes[offset + i];

		return value;
	}

	uint8_t u8(uint32_t offset, const char* what) const { return static_cast<uint8_t>(unsignedAt(offset, 1, what)); }
	uint16_t u16(uint32_t offset, const char* what) const { return static_cast<uint16_t>(unsignedAt(offset, 2, what)); }
	uint32_t u24(uint32_t offset, const char* what) const { return unsignedAt(offset, 3, what); }
	uint32_t u32(uint32_t offset, const char* what) const { return unsignedAt(offset, 4, what); }
	int16_t s16(uint32_t offset, const char* what) const { return static_cast<int16_t>(u16(offset, what)); }
	int32_t s32(uint32_t offset, const char* what) const { return static_cast<int32_t>(u32(offset, what)); }

	double f2dot14(uint32_t offset, const char* what) const { return s16(offset, what) / F2DOT14_ONE; }
	double fixed(uint32_t offset, const char* what) const { return s32(offset, what) / FIXED_ONE; }
	double fword(uint32_t offset, const char* what) const { return s16(offset, what); }
	// F2DOT14 half turns, as radians.
	double angle(uint32_t offset, const char* what) const { return f2dot14(offset, what) * std::numbers::pi; }

	// An offset stored at `field`, relative to `base`; zero (null) is an error where a table must be.
	uint32_t target(uint32_t base, uint32_t offset, const char* what) const {
		if(offset == 0) fail(std::string(what) + " of the table at byte " + std::to_string(base) + " is null");

		const uint64_t at = uint64_t(base) + offset;

		if(at >= _bytes.size())
			fail(std::string(what) + " of the table at byte " + std::to_string(base) + " points beyond the table");

		return static_cast<uint32_t>(at);
	}

	uint32_t size() const { return static_cast<uint32_t>(_bytes.size()); }

private:
	const std::vector<uint8_t>& _bytes;
};

ColorLine readColorLine(const Reader& r, uint32_t at, bool variable) {
	ColorLine line;
	const uint8_t extend = r.u8(at, "color line extend");

	// The spec: unknown extend values are treated as pad.
	line.extend = extend <= uint8_t(Extend::Reflect) ? Extend(extend) : Extend::Pad;

	const uint16_t count = r.u16(at + 1, "color line stop count");
	const uint32_t stride = variable ? VAR_COLOR_STOP_SIZE : COLOR_STOP_SIZE;

	// Checked before allocating: every stop must lie inside the table.
	if(count) r.u8(at + 3 + count * stride - 1, "color line stops");
	line.stops.reserve(count);

	for(uint32_t i = 0; i < count; i++) {
		const uint32_t s = at + 3 + i * stride;
		line.stops.push_back({r.f2dot14(s, "color stop offset"), r.u16(s + 2, "color stop palette index"),
			r.f2dot14(s + 4, "color stop alpha")});
	}

	return line;
}

Affine aroundCenter(const Affine& linear, double cx, double cy) {
	return Affine::translation(cx, cy) * linear * Affine::translation(-cx, -cy);
}

Affine rotation(double radians) {
	const double c = std::cos(radians), s = std::sin(radians);
	return {c, -s, 0, s, c, 0};
}

// Skia's skew: x' = x - tan(xAngle) y, y' = y + tan(yAngle) x.
Affine skew(double xAngle, double yAngle) { return {1, -std::tan(xAngle), 0, std::tan(yAngle), 1, 0}; }

} // namespace

std::optional<Affine> Affine::inverse() const {
	const double det = xx * yy - xy * yx;

	if(det == 0 || !std::isfinite(det)) return std::nullopt;

	const double ixx = yy / det, ixy = -xy / det, iyx = -yx / det, iyy = xx / det;

	return Affine{ixx, ixy, -(ixx * dx + ixy * dy), iyx, iyy, -(iyx * dx + iyy * dy)};
}

Affine operator*(const Affine& a, const Affine& b) {
	return {a.xx * b.xx + a.xy * b.yx, a.xx * b.xy + a.xy * b.yy, a.xx * b.dx + a.xy * b.dy + a.dx,
		a.yx * b.xx + a.yy * b.yx, a.yx * b.xy + a.yy * b.yy, a.yx * b.dx + a.yy * b.dy + a.dy};
}

const char* compositeModeName(CompositeMode mode) {
	static constexpr std::array<const char*, 28> NAMES = {"CLEAR", "SRC", "DEST", "SRC_OVER", "DEST_OVER", "SRC_IN",
		"DEST_IN", "SRC_OUT", "DEST_OUT", "SRC_ATOP", "DEST_ATOP", "XOR", "PLUS", "SCREEN", "OVERLAY", "DARKEN",
		"LIGHTEN", "COLOR_DODGE", "COLOR_BURN", "HARD_LIGHT", "SOFT_LIGHT", "DIFFERENCE", "EXCLUSION", "MULTIPLY",
		"HSL_HUE", "HSL_SATURATION", "HSL_COLOR", "HSL_LUMINOSITY"};
	const auto index = static_cast<std::size_t>(mode);

	return index < NAMES.size() ? NAMES[index] : "unknown";
}

Table::Table(std::vector<uint8_t> bytes): _bytes(std::move(bytes)) {
	const Reader r(_bytes);

	_version = r.u16(0, "version");

	if(_version == 0) return;

	if(_version != 1) fail("version " + std::to_string(_version) + " is not supported");

	if(r.size() < HEADER_V1_SIZE) fail("the version 1 header needs 34 bytes, the table has " + std::to_string(r.size()));

	const auto optionalTarget = [&](uint32_t field, const char* what) {
		const uint32_t offset = r.u32(field, what);
		return offset ? r.target(0, offset, what) : 0;
	};

	_baseGlyphList = optionalTarget(14, "BaseGlyphList offset");
	_layerList = optionalTarget(18, "LayerList offset");
	_clipList = optionalTarget(22, "ClipList offset");
}

std::optional<uint32_t> Table::rootPaint(uint16_t glyph) const {
	if(_version < 1 || _baseGlyphList == 0) return std::nullopt;

	const Reader r(_bytes);
	const uint32_t count = r.u32(_baseGlyphList, "BaseGlyphList count");
	uint32_t lo = 0, hi = count;

	// Records are sorted by glyph id.
	while(lo < hi) {
		const uint32_t mid = lo + (hi - lo) / 2;
		const uint32_t record = _baseGlyphList + 4 + mid * BASE_GLYPH_PAINT_RECORD_SIZE;
		const uint16_t id = r.u16(record, "BaseGlyphPaintRecord glyph");

		if(id < glyph) lo = mid + 1;
		else if(id > glyph) hi = mid;
		else return r.target(_baseGlyphList, r.u32(record + 2, "BaseGlyphPaintRecord paint"), "BaseGlyphPaintRecord paint");
	}

	return std::nullopt;
}

std::optional<ClipBox> Table::clipBox(uint16_t glyph) const {
	if(_version < 1 || _clipList == 0) return std::nullopt;

	const Reader r(_bytes);
	const uint32_t count = r.u32(_clipList + 1, "ClipList count");

	for(uint32_t i = 0; i < count; i++) {
		const uint32_t clip = _clipList + 5 + i * CLIP_RECORD_SIZE;

		if(glyph < r.u16(clip, "Clip start glyph") || glyph > r.u16(clip + 2, "Clip end glyph")) continue;

		const uint32_t box = r.target(_clipList, r.u24(clip + 4, "Clip box"), "Clip box");

		return ClipBox{r.fword(box + 1, "ClipBox xMin"), r.fword(box + 3, "ClipBox yMin"), r.fword(box + 5, "ClipBox xMax"),
			r.fword(box + 7, "ClipBox yMax")};
	}

	return std::nullopt;
}

uint32_t Table::layerPaint(uint32_t index) const {
	const Reader r(_bytes);

	if(_layerList == 0) fail("a PaintColrLayers needs a LayerList, and there is none");

	if(index >= r.u32(_layerList, "LayerList count")) fail("layer " + std::to_string(index) + " is beyond the LayerList");

	return r.target(_layerList, r.u32(_layerList + 4 + index * 4, "LayerList paint"), "LayerList paint");
}

Paint Table::paint(uint32_t at) const {
	const Reader r(_bytes);
	Paint p;
	p.format = r.u8(at, "paint format");

	// Variable formats are the static format + 1, with the same leading fields.
	const bool variable = p.format >= 3 && p.format <= 31 && p.format % 2 == 1 && p.format != 11;
	const uint8_t base = variable ? static_cast<uint8_t>(p.format - 1) : p.format;
	const auto child = [&](uint32_t field, const char* what) { return r.target(at, r.u24(field, what), what); };

	switch(base) {
	case 1:
		p.type = Paint::Type::ColrLayers;
		p.numLayers = r.u8(at + 1, "PaintColrLayers count");
		p.firstLayer = r.u32(at + 2, "PaintColrLayers first layer");
		break;
	case 2:
		p.type = Paint::Type::Solid;
		p.paletteIndex = r.u16(at + 1, "PaintSolid palette index");
		p.alpha = r.f2dot14(at + 3, "PaintSolid alpha");
		break;
	case 4:
	case 6:
	case 8: {
		p.colorLine = readColorLine(r, child(at + 1, "color line"), variable);
		p.x0 = r.fword(at + 4, "gradient x0");
		p.y0 = r.fword(at + 6, "gradient y0");

		if(base == 4) {
			p.type = Paint::Type::LinearGradient;
			p.x1 = r.fword(at + 8, "gradient x1");
			p.y1 = r.fword(at + 10, "gradient y1");
			p.x2 = r.fword(at + 12, "gradient x2");
			p.y2 = r.fword(at + 14, "gradient y2");
		} else if(base == 6) {
			p.type = Paint::Type::RadialGradient;
			p.r0 = r.u16(at + 8, "gradient radius0");
			p.x1 = r.fword(at + 10, "gradient x1");
			p.y1 = r.fword(at + 12, "gradient y1");
			p.r1 = r.u16(at + 14, "gradient radius1");
		} else {
			p.type = Paint::Type::SweepGradient;
			// Sweep angles are stored with a bias of one half turn (so +360 degrees fits).
			p.startAngle = r.angle(at + 8, "sweep start angle") + std::numbers::pi;
			p.endAngle = r.angle(at + 10, "sweep end angle") + std::numbers::pi;
		}
		break;
	}
	case 10:
		p.type = Paint::Type::Glyph;
		p.child = child(at + 1, "PaintGlyph paint");
		p.glyph = r.u16(at + 4, "PaintGlyph glyph");
		break;
	case 11:
		p.type = Paint::Type::ColrGlyph;
		p.glyph = r.u16(at + 1, "PaintColrGlyph glyph");
		break;
	case 32:
		p.type = Paint::Type::Composite;
		p.child = child(at + 1, "PaintComposite source");
		p.compositeMode = CompositeMode(r.u8(at + 4, "PaintComposite mode"));
		p.backdrop = child(at + 5, "PaintComposite backdrop");
		break;
	default: {
		if(base < 12 || base > 30) fail("paint format " + std::to_string(p.format) + " at byte " + std::to_string(at) + " is unknown");

		p.type = Paint::Type::Transform;
		p.child = child(at + 1, "transform paint");
		const uint32_t v = at + 4;

		switch(base) {
		case 12: {
			const uint32_t m = child(at + 4, "PaintTransform matrix");
			p.transform = {r.fixed(m, "xx"), r.fixed(m + 8, "xy"), r.fixed(m + 16, "dx"), r.fixed(m + 4, "yx"),
				r.fixed(m + 12, "yy"), r.fixed(m + 20, "dy")};
			break;
		}
		case 14: p.transform = Affine::translation(r.fword(v, "dx"), r.fword(v + 2, "dy")); break;
		case 16: p.transform = Affine::scaling(r.f2dot14(v, "scaleX"), r.f2dot14(v + 2, "scaleY")); break;
		case 18:
			p.transform = aroundCenter(Affine::scaling(r.f2dot14(v, "scaleX"), r.f2dot14(v + 2, "scaleY")),
				r.fword(v + 4, "centerX"), r.fword(v + 6, "centerY"));
			break;
		case 20: p.transform = Affine::scaling(r.f2dot14(v, "scale"), r.f2dot14(v, "scale")); break;
		case 22:
			p.transform = aroundCenter(Affine::scaling(r.f2dot14(v, "scale"), r.f2dot14(v, "scale")),
				r.fword(v + 2, "centerX"), r.fword(v + 4, "centerY"));
			break;
		case 24: p.transform = rotation(r.angle(v, "angle")); break;
		case 26: p.transform = aroundCenter(rotation(r.angle(v, "angle")), r.fword(v + 2, "centerX"), r.fword(v + 4, "centerY")); break;
		case 28: p.transform = skew(r.angle(v, "xSkewAngle"), r.angle(v + 2, "ySkewAngle")); break;
		case 30:
			p.transform = aroundCenter(skew(r.angle(v, "xSkewAngle"), r.angle(v + 2, "ySkewAngle")), r.fword(v + 4, "centerX"),
				r.fword(v + 6, "centerY"));
			break;
		default: fail("paint format " + std::to_string(p.format) + " at byte " + std::to_string(at) + " is unknown");
		}
		break;
	}
	}

	return p;
}

} // namespace slughorn::colr
