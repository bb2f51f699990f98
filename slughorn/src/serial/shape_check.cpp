#include "serial/shape_check.hpp"

#include <algorithm>
#include <cstring>

#include "slughorn/serial.hpp"
#include "slughorn/detail/texture_layout.hpp"

namespace slughorn::serial::detail {

namespace {

constexpr std::size_t BAND_TEXEL_BYTES = 8;

// Failures of one shape: "shapes[index].<field>: <problem>".
struct ShapeErrors {
	std::size_t index;
	const std::string& source;

	[[noreturn]] void fail(const std::string& field, const std::string& problem) const {
		throw ReadError(source, "shapes[" + std::to_string(index) + "]" + (field.empty() ? "" : "." + field), problem);
	}
};

// A shape's band block, every read checked against the band texture and the block limit.
class BandBlock {
public:
	BandBlock(const Atlas::TextureData& band, std::size_t base, const ShapeErrors& errors)
		: _data(band.bytes.data() + base * BAND_TEXEL_BYTES),
		  _limit(std::min(std::size_t(band.width) * band.height - base, std::size_t(Atlas::MAX_BAND_BLOCK_TEXELS))), _errors(errors) {}

	std::size_t limit() const noexcept { return _limit; }

	uint16_t channel(std::size_t texel, uint32_t component) const {
		if(texel >= _limit)
			_errors.fail("", "band data at block texel " + std::to_string(texel) + " is past the band texture or the block limit (" +
				std::to_string(_limit) + " texels from band_tex_x/y)");

		return at(texel * layout::CHANNELS + component);
	}

	// The largest of `count` references from block texel `offset` (checked to fit).
	uint32_t largestReference(uint32_t header, uint32_t count, uint32_t offset) const {
		if(std::size_t(offset) + (count + layout::REFS_PER_TEXEL - 1) / layout::REFS_PER_TEXEL > _limit)
			_errors.fail("", "band header " + std::to_string(header) + " lists " + std::to_string(count) + " curves at block texel " +
				std::to_string(offset) + ", past the band texture or the block limit (" + std::to_string(_limit) + " texels)");

		uint32_t largest = 0;

		for(uint32_t i = 0; i < count; i++) largest = std::max<uint32_t>(largest, at(std::size_t(offset) * layout::CHANNELS + i));

		return largest;
	}

private:
	uint16_t at(std::size_t channelIndex) const {
		uint16_t value;

		std::memcpy(&value, _data + channelIndex * 2, sizeof(value));

		return value;
	}

	const uint8_t* _data;
	std::size_t _limit;
	const ShapeErrors& _errors;
};

void checkSplits(const std::vector<slug_t>& splits, const char* field, const ShapeErrors& errors) {
	for(std::size_t i = 0; i < splits.size(); i++)
		if(!(splits[i] > 0 && splits[i] < 1))
			errors.fail(std::string(field) + "[" + std::to_string(i) + "]", "is " + std::to_string(splits[i]) + ", outside (0, 1)");
}

// The band count of an indirect axis: its table must be a run of consecutive bands from 0.
uint32_t tableBands(const BandBlock& block, uint32_t tableTexel, const char* axis, const ShapeErrors& errors) {
	uint32_t previous = 0;

	for(uint32_t slot = 0; slot < layout::INDIRECTION_SLOTS; slot++) {
		const uint32_t band = block.channel(tableTexel + slot / layout::CHANNELS, slot % layout::CHANNELS);

		if(band < previous || band > previous + 1 || (slot == 0 && band != 0))
			errors.fail("", std::string("the ") + axis + " indirection table is not a run of consecutive bands from 0 (slot " +
				std::to_string(slot) + " holds " + std::to_string(band) + ")");

		previous = band;
	}

	return previous + 1;
}

void checkPositions(const Shape& s, const Atlas::Textures& textures, const ShapeErrors& errors) {
	const Atlas::TextureData& band = textures.bandTexture;
	const Atlas::TextureData& curve = textures.curveTexture;
	const auto outside = [&](const char* field, uint32_t value, uint32_t limit, const char* what, const char* side) {
		if(value >= limit) errors.fail(field, "is " + std::to_string(value) + ": " + what + " (" + side + " " + std::to_string(limit) + ")");
	};
	// An empty shape reads nothing: Atlas::build() may leave it just past the last texel.
	const auto rowLimit = [&](uint32_t x, uint32_t height) { return s.empty() && x == 0 ? height + 1 : height; };

	outside("band_tex_x", s.bandTexX, band.width, "the band block is outside the band texture", "width");
	outside("band_tex_y", s.bandTexY, rowLimit(s.bandTexX, band.height), "the band block is outside the band texture", "height");
	outside("curve_tex_x", s.curveTexX, curve.width, "the curves are outside the curve texture", "width");
	outside("curve_tex_y", s.curveTexY, rowLimit(s.curveTexX, curve.height), "the curves are outside the curve texture", "height");
}

} // namespace

void checkShape(const Shape& s, const Atlas::Textures& textures, std::size_t index, const std::string& source) {
	const ShapeErrors errors{index, source};

	if(!(s.frameSize > 0)) errors.fail("frame_size", "is " + std::to_string(s.frameSize) + ", not > 0");

	checkSplits(s.splitsX, "splits_x", errors);
	checkSplits(s.splitsY, "splits_y", errors);

	if(s.bandIndirectX && s.bandMaxX != layout::INDIRECTION_SLOTS - 1)
		errors.fail("band_max_x", "is " + std::to_string(s.bandMaxX) + ", but an indirect axis addresses 32 slots (31)");
	if(s.bandIndirectY && s.bandMaxY != layout::INDIRECTION_SLOTS - 1)
		errors.fail("band_max_y", "is " + std::to_string(s.bandMaxY) + ", but an indirect axis addresses 32 slots (31)");

	checkPositions(s, textures, errors);

	const Atlas::TextureData& band = textures.bandTexture;
	const Atlas::TextureData& curve = textures.curveTexture;
	const BandBlock block(band, std::size_t(s.bandTexY) * band.width + s.bandTexX, errors);
	const uint32_t bandsY = s.bandIndirectY ? tableBands(block, 0, "Y", errors) : s.bandMaxY + 1;
	const uint32_t bandsX = s.bandIndirectX ? tableBands(block, s.bandIndirectY ? layout::INDIRECTION_TEXELS : 0, "X", errors) : s.bandMaxX + 1;
	const uint32_t headerBase = layout::headerStart(s.bandIndirectX, s.bandIndirectY);
	// Reference r reads curve texels r and r + 1 from the shape's first curve texel.
	const std::size_t curveTexels = std::size_t(curve.width) * curve.height - (std::size_t(s.curveTexY) * curve.width + s.curveTexX);

	for(uint32_t h = 0; h < bandsY + bandsX; h++) {
		const std::size_t at = headerBase + h / layout::HEADERS_PER_TEXEL;
		const uint32_t component = (h % layout::HEADERS_PER_TEXEL) * 2;
		const uint32_t count = block.channel(at, component);

		if(count == 0) continue;

		const uint32_t largest = block.largestReference(h, count, block.channel(at, component + 1));

		if(std::size_t(largest) + 2 > curveTexels)
			errors.fail("", "band header " + std::to_string(h) + " references curve " + std::to_string(largest) +
				", which reads past the curve texture (" + std::to_string(curveTexels) + " texels from curve_tex_x/y)");
	}

	if(!s.bandCells) return;

	const std::size_t cellBase = headerBase + layout::headerTexels(bandsY + bandsX);

	for(uint32_t k = 0; k * layout::CELLS_PER_CHANNEL < bandsX * bandsY; k++) {
		const int bad = layout::invalidCell(block.channel(cellBase + k / layout::CHANNELS, k % layout::CHANNELS));

		if(bad >= 0)
			errors.fail("band_cells", "cell " + std::to_string(k * layout::CELLS_PER_CHANNEL + uint32_t(bad)) + " of the cell table holds the unknown state 2");
	}
}

} // namespace slughorn::serial::detail
