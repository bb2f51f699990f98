// Shape table (FORMAT.md, "Shape table"): `count` records of RECORD_BYTES, then the explicit
// splits (float32, record order, X before Y), then the names of named keys (UTF-8, record order).

#include "serial/shape_table.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "serial/bytes.hpp"
#include "serial/shape_check.hpp"
#include "serial/splits.hpp"
#include "slughorn/serial.hpp"

namespace slughorn::serial::detail {

namespace {

constexpr std::size_t RECORD_BYTES = 72;

enum Flag : uint8_t {
	NAME_KEY = 1,          // key holds the byte length of a name, not a codepoint
	EVEN_ODD = 2,          // fill rule evenodd (else nonzero)
	INDIRECT_X = 4,
	INDIRECT_Y = 8,
	UNIFORM_SPLITS_X = 16, // splits_x are uniformSplits(band_max_x); none stored
	UNIFORM_SPLITS_Y = 32,
	BAND_CELLS = 64,       // the band block has a cell table
	WINDING_OVERLAPS = 128
};

// The float fields of a record, in file order.
using FloatField = slug_t Shape::*;
constexpr std::pair<const char*, FloatField> FLOAT_FIELDS[] = {{"advance", &Shape::advance}, {"bearing_x", &Shape::bearingX},
	{"bearing_y", &Shape::bearingY}, {"width", &Shape::width}, {"height", &Shape::height}, {"origin_x", &Shape::originX},
	{"origin_y", &Shape::originY}, {"frame_x", &Shape::frameX}, {"frame_y", &Shape::frameY}, {"frame_size", &Shape::frameSize},
	{"band_scale_x", &Shape::bandScaleX}, {"band_scale_y", &Shape::bandScaleY}, {"band_offset_x", &Shape::bandOffsetX},
	{"band_offset_y", &Shape::bandOffsetY}};
// Byte offsets in a record (FORMAT.md, "Shape table"); the writer appends them in this order.
constexpr std::size_t KEY_AT = 0;
constexpr std::size_t BAND_TEX_AT = 4;     // u16 x, u16 y
constexpr std::size_t BAND_MAX_AT = 8;     // u8 x, u8 y
constexpr std::size_t SPLIT_COUNTS_AT = 10; // u8 x, u8 y
constexpr std::size_t FLAGS_AT = 12;       // then three zero bytes
constexpr std::size_t FLOATS_AT = 16;

static_assert(FLOATS_AT + std::size(FLOAT_FIELDS) * sizeof(slug_t) == RECORD_BYTES);

uint8_t small(std::size_t value, const Shape& shape, const char* what) {
	if(value > std::numeric_limits<uint8_t>::max())
		throw std::invalid_argument("slughorn::serial: '" + shape.key.str() + "' has " + std::to_string(value) + " " + what + "; atlas files hold at most 255");

	return static_cast<uint8_t>(value);
}

uint16_t position(uint32_t value) {
	// Atlas textures are at most 16384 texels wide and high.
	static_assert(Atlas::MAX_TEXTURE_WIDTH <= 65536 && Atlas::MAX_TEXTURE_HEIGHT <= 65536);

	return static_cast<uint16_t>(value);
}

template<typename T>
T field(const uint8_t* record, std::size_t at) {
	T value;

	std::memcpy(&value, record + at, sizeof(T));

	return value;
}

} // namespace

std::vector<uint8_t> encodeShapeTable(const std::vector<Shape>& shapes) {
	std::vector<uint8_t> out;
	std::vector<slug_t> splits;
	std::string names;

	out.reserve(shapes.size() * RECORD_BYTES);

	for(const Shape& s : shapes) {
		const bool uniformX = hasUniformSplits(s.splitsX, s.bandMaxX);
		const bool uniformY = hasUniformSplits(s.splitsY, s.bandMaxY);
		const uint8_t flags = static_cast<uint8_t>((s.key.isName() ? NAME_KEY : 0) | (s.fillRule == FillRule::EvenOdd ? EVEN_ODD : 0) |
			(s.bandIndirectX ? INDIRECT_X : 0) | (s.bandIndirectY ? INDIRECT_Y : 0) | (uniformX ? UNIFORM_SPLITS_X : 0) |
			(uniformY ? UNIFORM_SPLITS_Y : 0) | (s.bandCells ? BAND_CELLS : 0) |
			(s.windingOverlaps ? WINDING_OVERLAPS : 0));

		append(out, s.key.isName() ? static_cast<uint32_t>(s.key.name().size()) : s.key.codepoint());
		append(out, position(s.bandTexX));
		append(out, position(s.bandTexY));
		append(out, small(s.bandMaxX, s, "X bands"));
		append(out, small(s.bandMaxY, s, "Y bands"));
		append(out, uniformX ? uint8_t(0) : small(s.splitsX.size(), s, "X splits"));
		append(out, uniformY ? uint8_t(0) : small(s.splitsY.size(), s, "Y splits"));
		append(out, flags);
		out.resize(out.size() + 3, 0); // reserved

		for(const auto& [name, member] : FLOAT_FIELDS) {
			if(!std::isfinite(s.*member))
				throw std::invalid_argument("slughorn::serial: '" + s.key.str() + "' has a non-finite " + name + "; atlas files hold finite values only");

			append(out, s.*member);
		}

		if(!uniformX) splits.insert(splits.end(), s.splitsX.begin(), s.splitsX.end());
		if(!uniformY) splits.insert(splits.end(), s.splitsY.begin(), s.splitsY.end());
		if(s.key.isName()) names += s.key.name();
	}

	for(slug_t split : splits) {
		if(!std::isfinite(split)) throw std::invalid_argument("slughorn::serial: a shape has a non-finite split; atlas files hold finite values only");

		append(out, split);
	}

	out.insert(out.end(), names.begin(), names.end());

	return out;
}

std::vector<Shape> decodeShapeTable(std::span<const uint8_t> bytes, uint32_t count, const Field& view, const std::string& source) {
	if(count > bytes.size() / RECORD_BYTES)
		view.fail("holds " + std::to_string(bytes.size()) + " bytes, too few for " + std::to_string(count) + " records of " +
			std::to_string(RECORD_BYTES));

	// The splits and names after the records: their sizes first, to find where the names start.
	uint64_t splitBytes = 0;

	for(uint32_t i = 0; i < count; i++) {
		const uint8_t* record = bytes.data() + std::size_t(i) * RECORD_BYTES;

		splitBytes += (std::size_t(record[SPLIT_COUNTS_AT]) + record[SPLIT_COUNTS_AT + 1]) * sizeof(slug_t);
	}

	const std::size_t recordBytes = std::size_t(count) * RECORD_BYTES;

	if(splitBytes > bytes.size() - recordBytes)
		view.fail("the records ask for " + std::to_string(splitBytes) + " bytes of splits, but only " +
			std::to_string(bytes.size() - recordBytes) + " follow them");

	ByteReader splits(bytes.subspan(recordBytes, splitBytes), view);
	ByteReader names(bytes.subspan(recordBytes + splitBytes), view);
	std::vector<Shape> shapes(count);

	for(uint32_t i = 0; i < count; i++) {
		const uint8_t* record = bytes.data() + std::size_t(i) * RECORD_BYTES;
		const auto fail = [&](const char* name, const std::string& problem) {
			throw ReadError(source, "shapes[" + std::to_string(i) + "]." + name, problem);
		};
		const uint8_t flags = record[FLAGS_AT];
		Shape& s = shapes[i];

		if(record[FLAGS_AT + 1] || record[FLAGS_AT + 2] || record[FLAGS_AT + 3]) fail("flags", "is followed by non-zero reserved bytes");

		const uint32_t key = field<uint32_t>(record, KEY_AT);

		if(flags & NAME_KEY) {
			const std::span<const uint8_t> name = names.take(key, "a name");

			s.key = Key(std::string_view(reinterpret_cast<const char*>(name.data()), name.size()));
		}

		else s.key = Key(key);

		s.index = i;
		s.fillRule = flags & EVEN_ODD ? FillRule::EvenOdd : FillRule::NonZero;
		s.bandTexX = field<uint16_t>(record, BAND_TEX_AT);
		s.bandTexY = field<uint16_t>(record, BAND_TEX_AT + 2);
		s.bandMaxX = record[BAND_MAX_AT];
		s.bandMaxY = record[BAND_MAX_AT + 1];
		s.bandIndirectX = flags & INDIRECT_X;
		s.bandIndirectY = flags & INDIRECT_Y;
		s.bandCells = flags & BAND_CELLS;
		s.windingOverlaps = flags & WINDING_OVERLAPS;

		for(std::size_t f = 0; f < std::size(FLOAT_FIELDS); f++) {
			const slug_t value = field<slug_t>(record, FLOATS_AT + f * sizeof(slug_t));

			if(!std::isfinite(value)) fail(FLOAT_FIELDS[f].first, "is " + std::to_string(value) + ", not a finite single-precision number");

			s.*FLOAT_FIELDS[f].second = value;
		}

		const auto readSplits = [&](std::vector<slug_t>& out, uint8_t stored, bool uniform, uint32_t bandMax, const char* name) {
			if(uniform && stored) fail(name, "are uniform, yet " + std::to_string(stored) + " are stored");

			if(uniform) out = uniformSplits(bandMax);
			else if(stored) {
				out.resize(stored);
				std::memcpy(out.data(), splits.take(out.size() * sizeof(slug_t), "the splits").data(), out.size() * sizeof(slug_t));
				checkSplits(out, i, name, source);
			}
		};

		readSplits(s.splitsX, record[SPLIT_COUNTS_AT], flags & UNIFORM_SPLITS_X, s.bandMaxX, "splits_x");
		readSplits(s.splitsY, record[SPLIT_COUNTS_AT + 1], flags & UNIFORM_SPLITS_Y, s.bandMaxY, "splits_y");
	}

	if(names.left() != 0) view.fail(std::to_string(names.left()) + " bytes are left after the names of the " + std::to_string(count) + " records");

	return shapes;
}

} // namespace slughorn::serial::detail
