#include "bands/band_block.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <tuple>
#include <vector>

#include "bands/band_cells.hpp"
#include "slughorn/detail/texture_layout.hpp"

namespace slughorn {

namespace {

constexpr std::size_t texelBytes(Atlas::TextureFormat format) {
	switch(format) {
		case Atlas::TextureFormat::RGBA32F: return 16;
		case Atlas::TextureFormat::RGBA16UI: return 8;
		case Atlas::TextureFormat::RGBA8: return 4;
	}

	return 0;
}

constexpr std::size_t BAND_TEXEL_BYTES = texelBytes(Atlas::TextureFormat::RGBA16UI);
constexpr std::size_t CURVE_TEXEL_BYTES = texelBytes(Atlas::TextureFormat::RGBA32F);

std::string fieldMessage(const Shape& shape, const std::string& field, const std::string& problem, const std::string& context) {
	return (context.empty() ? "" : context + ": ") + "shape '" + shape.key.str() + "': " + (field.empty() ? "" : field + ": ") + problem;
}

[[noreturn]] void fail(const Shape& shape, const std::string& field, const std::string& problem) {
	throw BandBlockError(shape, field, problem);
}

// A shape's band block, every read checked against the band texture and the block limit.
class BlockReader {
public:
	BlockReader(const Shape& shape, const Atlas::TextureData& band, std::size_t base)
		: _shape(shape), _data(band.bytes.data() + base * BAND_TEXEL_BYTES),
		  _limit(std::min(std::size_t(band.width) * band.height - base, std::size_t(Atlas::MAX_BAND_BLOCK_TEXELS))) {}

	uint16_t channel(std::size_t texel, uint32_t component) const {
		if(texel >= _limit) failPast(texel);

		return at(texel * layout::CHANNELS + component);
	}

	// The largest of `count` references from block texel `offset` (checked to fit). Called for
	// every list: kept small enough to inline, the failure out of line.
	uint32_t largestReference(uint32_t header, uint32_t count, uint32_t offset) const {
		if(std::size_t(offset) + (count + layout::REFS_PER_TEXEL - 1) / layout::REFS_PER_TEXEL > _limit) failList(header, count, offset);

		const uint8_t* refs = _data + std::size_t(offset) * BAND_TEXEL_BYTES;
		uint32_t largest = 0;

		for(uint32_t i = 0; i < count; i++) {
			uint16_t ref;

			std::memcpy(&ref, refs + 2 * std::size_t(i), sizeof(ref));
			largest = std::max<uint32_t>(largest, ref);
		}

		return largest;
	}

	// How many of `headers` band headers from block texel `headerBase` lie inside the block.
	uint32_t headersInside(uint32_t headerBase, uint32_t headers) const {
		if(headerBase >= _limit) return 0;

		return static_cast<uint32_t>(std::min<std::size_t>(headers, (_limit - headerBase) * layout::HEADERS_PER_TEXEL));
	}

	// The first of `cells` cell states from block texel `base` that is the unknown state 2, or
	// -1; the channels holding them must lie inside the block (else it fails as channel() does,
	// after the states inside are checked). Four channels (32 cells) per load.
	int64_t firstInvalidCell(std::size_t base, uint32_t cells) const {
		constexpr uint64_t LOW_BITS = 0x5555555555555555u;
		const std::size_t channels = (std::size_t(cells) + layout::CELLS_PER_CHANNEL - 1) / layout::CELLS_PER_CHANNEL;
		const std::size_t inside = base >= _limit ? 0 : std::min(channels, (_limit - base) * layout::CHANNELS);
		const uint8_t* states = _data + base * BAND_TEXEL_BYTES;

		// The cells in state 2 (high bit set, low bit clear) as their low bits.
		const auto invalid = [](uint64_t four) { return (four >> 1) & ~four & LOW_BITS; };
		std::size_t c = 0;

		for(; c + layout::CHANNELS <= inside; c += layout::CHANNELS) {
			uint64_t four;

			std::memcpy(&four, states + 2 * c, sizeof(four));

			if(const uint64_t bad = invalid(four)) return int64_t(c * layout::CELLS_PER_CHANNEL) + std::countr_zero(bad) / 2;
		}

		if(c < inside) {
			uint64_t four = 0;

			std::memcpy(&four, states + 2 * c, 2 * (inside - c));

			if(const uint64_t bad = invalid(four)) return int64_t(c * layout::CELLS_PER_CHANNEL) + std::countr_zero(bad) / 2;
		}

		if(inside < channels) failPast(base + inside / layout::CHANNELS);

		return -1;
	}

	// Channel `channelIndex` of the block, unchecked: for data already checked to fit.
	uint16_t at(std::size_t channelIndex) const {
		uint16_t value;

		std::memcpy(&value, _data + channelIndex * 2, sizeof(value));

		return value;
	}

	// The bytes of the block from channel `channelIndex`, unchecked like at().
	const uint8_t* bytes(std::size_t channelIndex) const { return _data + channelIndex * 2; }

private:
	[[noreturn]] void failList(uint32_t header, uint32_t count, uint32_t offset) const {
		fail(_shape, "", "band header " + std::to_string(header) + " lists " + std::to_string(count) + " curves at block texel " +
			std::to_string(offset) + ", past the band texture or the block limit (" + std::to_string(_limit) + " texels)");
	}

	[[noreturn]] void failPast(std::size_t texel) const {
		fail(_shape, "", "band data at block texel " + std::to_string(texel) + " is past the band texture or the block limit (" +
			std::to_string(_limit) + " texels from band_tex_x/y)");
	}

	const Shape& _shape;
	const uint8_t* _data;
	std::size_t _limit;
};

// One band header: list length and offset.
struct Header {
	uint32_t count;
	uint32_t offset;
};

// Header h of the headers from block texel `headerBase`, checked to lie in the block (failing
// as BlockReader::channel() does).
Header header(const BlockReader& block, uint32_t headerBase, uint32_t h) {
	const std::size_t at = headerBase + h / layout::HEADERS_PER_TEXEL;
	const uint32_t component = (h % layout::HEADERS_PER_TEXEL) * 2;

	return {block.channel(at, component), block.channel(at, component + 1)};
}

// The same, unchecked: for headers that BlockReader::headersInside() counts. A header is two
// channels, so header h starts at channel 2h of the headers.
Header headerInBlock(const BlockReader& block, uint32_t headerBase, uint32_t h) {
	static_assert(layout::CHANNELS == 2 * layout::HEADERS_PER_TEXEL);

	const std::size_t at = std::size_t(headerBase) * layout::CHANNELS + 2 * std::size_t(h);

	return {block.at(at), block.at(at + 1)};
}

void checkFrame(const Shape& s) {
	if(!(s.frameSize > 0) || !std::isfinite(s.frameSize)) fail(s, "frame_size", "is " + std::to_string(s.frameSize) + ", not a finite number > 0");
	if(!std::isfinite(s.frameX)) fail(s, "frame_x", "is " + std::to_string(s.frameX) + ", not finite");
	if(!std::isfinite(s.frameY)) fail(s, "frame_y", "is " + std::to_string(s.frameY) + ", not finite");
}

void checkBandParameters(const Shape& s) {
	for(const auto& [field, max, indirect] : {std::tuple{"band_max_x", s.bandMaxX, s.bandIndirectX}, std::tuple{"band_max_y", s.bandMaxY, s.bandIndirectY}}) {
		if(max >= Atlas::MAX_BANDS) fail(s, field, "is " + std::to_string(max) + ", more than " + std::to_string(Atlas::MAX_BANDS - 1));
		if(indirect && max != layout::INDIRECTION_SLOTS - 1)
			fail(s, field, "is " + std::to_string(max) + ", but an indirect axis addresses 32 slots (31)");
	}
}

// Positions inside the textures. An empty shape has no curve texels: Atlas::build() may leave
// its curve position just past the last texel.
void checkPositions(const Shape& s, const Atlas::TextureData& curve, const Atlas::TextureData& band) {
	const auto outside = [&](const char* field, uint32_t value, uint32_t limit, const char* what, const char* side) {
		if(value >= limit) fail(s, field, "is " + std::to_string(value) + ": " + what + " (" + side + " " + std::to_string(limit) + ")");
	};
	const uint32_t curveRows = s.empty() && s.curveTexX == 0 ? curve.height + 1 : curve.height;

	outside("band_tex_x", s.bandTexX, band.width, "the band block is outside the band texture", "width");
	outside("band_tex_y", s.bandTexY, band.height, "the band block is outside the band texture", "height");
	outside("curve_tex_x", s.curveTexX, curve.width, "the curves are outside the curve texture", "width");
	outside("curve_tex_y", s.curveTexY, curveRows, "the curves are outside the curve texture", "height");
}

// An indirect axis's table (its band count is its last entry + 1): a run of consecutive bands
// from 0, so each band's slots are contiguous.
void readTable(const BlockReader& block, uint32_t tableTexel, const char* axis, const Shape& s, AxisBands& bands) {
	uint32_t previous = 0;

	for(uint32_t slot = 0; slot < layout::INDIRECTION_SLOTS; slot++) {
		const uint32_t band = block.channel(tableTexel + slot / layout::CHANNELS, slot % layout::CHANNELS);

		if(band < previous || band > previous + 1 || (slot == 0 && band != 0))
			fail(s, "", std::string("the ") + axis + " indirection table is not a run of consecutive bands from 0 (slot " +
				std::to_string(slot) + " holds " + std::to_string(band) + ")");

		bands.slotToBand[slot] = static_cast<uint16_t>(band);
		previous = band;
	}

	bands.count = previous + 1;
}

// The index mapping of one axis as the block and the shape store it (no band ranges).
AxisBands axisOf(const BlockReader& block, const Shape& s, bool xAxis, uint32_t tableTexel) {
	AxisBands axis;

	axis.indirect = xAxis ? s.bandIndirectX : s.bandIndirectY;
	axis.scale = xAxis ? s.bandScaleX : s.bandScaleY;
	axis.offset = xAxis ? s.bandOffsetX : s.bandOffsetY;
	axis.count = (xAxis ? s.bandMaxX : s.bandMaxY) + 1;

	if(axis.indirect) readTable(block, tableTexel, xAxis ? "X" : "Y", s, axis);

	return axis;
}

// The band of a local coordinate, as the shader finds it (NaN goes to band 0).
uint32_t bandOf(const AxisBands& axis, slug_t local) {
	const uint32_t max = axis.indirect ? layout::INDIRECTION_SLOTS - 1 : axis.count - 1;
	const slug_t index = local * axis.scale + axis.offset;
	const auto clamped = static_cast<uint32_t>(index > 0 ? std::min(index, cv(max)) : 0.0f);

	return axis.indirect ? axis.slotToBand[clamped] : clamped;
}

// The even bits of `pairs` (2-bit cell states, cell k at bits 2k) packed: bit k = bit 2k.
uint64_t evenBits(uint64_t pairs) {
	uint64_t v = pairs & 0x5555555555555555u;

	v = (v | v >> 1) & 0x3333333333333333u;
	v = (v | v >> 2) & 0x0F0F0F0F0F0F0F0Fu;
	v = (v | v >> 4) & 0x00FF00FF00FF00FFu;
	v = (v | v >> 8) & 0x0000FFFF0000FFFFu;

	return (v | v >> 16) & 0x00000000FFFFFFFFu;
}

// CellCheckScratch::lineRows values besides rows (which are below Atlas::MAX_BANDS).
constexpr uint16_t UNKNOWN_ROW = 0xFFFF;
constexpr uint16_t NOT_A_LINE = 0xFFFE;

static_assert(Atlas::MAX_BANDS < NOT_A_LINE);

// What the cell-table check needs per shape, kept per thread so that reading thousands of shapes
// allocates once.
struct CellCheckScratch {
	// Per curve texel: the rows whose lists hold it (CellMask words), and whether a column's does.
	std::vector<uint64_t> rows;
	std::vector<uint8_t> inColumns;
	// Per curve texel met in a column list and no row list: the row a horizontal line lies in
	// (UNKNOWN_ROW until first met, NOT_A_LINE), found once though the line is in many columns.
	std::vector<uint16_t> lineRows;
	// The cell table's bytes, zero-padded.
	std::vector<uint8_t> table;
	CellMask constant;
	CellMask full;
	CellMask reached;
	CellMask starts;
};

// The stored cell table against the band lists (FORMAT.md, "Cell table"): a constant cell must
// be one that no listed curve reaches (a curve in both its row's and its column's list, or a
// line along an axis, listed on the other axis only, lying in it), neighbouring constant cells
// must have one state, and each group start (CellMask::starts) the state of the winding number at
// its center, from the same lists and curve texels as the builder (CellClassifier).
class CellTableCheck {
public:
	CellTableCheck(const Shape& shape, const BlockReader& block, const BandBlockLayout& layout, const AxisBands& x, const AxisBands& y,
		const Atlas::TextureData& curveTexture)
		: _shape(shape), _block(block), _layout(layout), _x(x), _y(y),
		  _curves(curveTexture.bytes.data() + layout.curveBase * CURVE_TEXEL_BYTES) {}

	void run() {
		thread_local CellCheckScratch scratch;
		const uint32_t bandsY = _layout.bandsY;

		readStates(scratch);

		if(scratch.constant.words() == 1) markReached<1>(scratch);
		else markReached<0>(scratch);

		for(uint32_t bx = 0; bx < _layout.bandsX; bx++) {
			for(uint32_t w = 0; w < scratch.constant.words(); w++) {
				const uint64_t both = scratch.constant.column(bx)[w] & scratch.reached.column(bx)[w];

				if(both == 0) continue;

				const uint32_t by = w * CellMask::WORD_BITS + uint32_t(std::countr_zero(both));

				fail(_shape, "band_cells", "cell " + std::to_string(std::size_t(bx) * bandsY + by) + " (band x " + std::to_string(bx) +
					", band y " + std::to_string(by) + ") is stored as constant, but a curve of its bands' lists reaches it");
			}
		}

		checkGroupsAreUniform(scratch);
		scratch.constant.starts(scratch.starts);

		// The state of each group start from the winding number at its center (CellClassifier).
		for(uint32_t bx = 0; bx < _layout.bandsX; bx++) {
			for(uint32_t w = 0; w < scratch.starts.words(); w++) {
				for(uint64_t bits = scratch.starts.column(bx)[w]; bits != 0; bits &= bits - 1) {
					const uint32_t by = w * CellMask::WORD_BITS + uint32_t(std::countr_zero(bits));
					const double x = bandCenter(_x, bx);
					const double y = bandCenter(_y, by);
					const Header row = storedHeader(by);
					const uint8_t* list = listBytes(row);
					int winding = 0;

					for(uint32_t i = 0; i < row.count; i++) winding += windingPart(curve(reference(list, i)), x, y);

					const CellState expected = constantState(winding, _shape.fillRule);

					if(scratch.full.test(bx, by) != (expected == CellState::Full))
						fail(_shape, "band_cells", "cell " + std::to_string(std::size_t(bx) * bandsY + by) + " is stored as constant coverage " +
							(expected == CellState::Full ? "0" : "1") + ", but the winding number at its center gives coverage " +
							(expected == CellState::Full ? "1" : "0"));
				}
			}
		}
	}

private:
	// Neighbouring constant cells (a side in common, no curve between them) must have one state.
	void checkGroupsAreUniform(const CellCheckScratch& scratch) const {
		const CellMask& constant = scratch.constant;
		const CellMask& full = scratch.full;
		const auto differ = [&](uint32_t bx, uint32_t by, uint32_t nx, uint32_t ny) {
			const uint32_t bandsY = _layout.bandsY;

			fail(_shape, "band_cells", "cell " + std::to_string(std::size_t(bx) * bandsY + by) + " is stored as constant coverage " +
				std::to_string(int(full.test(bx, by))) + ", but its neighbour cell " + std::to_string(std::size_t(nx) * bandsY + ny) +
				", which no curve separates from it, as coverage " + std::to_string(int(full.test(nx, ny))));
		};

		for(uint32_t bx = 0; bx < _layout.bandsX; bx++) {
			for(uint32_t w = 0; w < constant.words(); w++) {
				// Bit b: cells b and b + 1 of the column; then cells b of this column and the next.
				const uint64_t up = constant.column(bx)[w] & constant.above(bx, w) & (full.column(bx)[w] ^ full.above(bx, w));

				if(up != 0) {
					const uint32_t by = w * CellMask::WORD_BITS + uint32_t(std::countr_zero(up));

					differ(bx, by, bx, by + 1);
				}

				if(bx + 1 == _layout.bandsX) continue;

				const uint64_t right = constant.column(bx)[w] & constant.column(bx + 1)[w] & (full.column(bx)[w] ^ full.column(bx + 1)[w]);

				if(right != 0) {
					const uint32_t by = w * CellMask::WORD_BITS + uint32_t(std::countr_zero(right));

					differ(bx, by, bx + 1, by);
				}
			}
		}
	}

	// The constant and full cells of the stored table, 32 cells (64 bits of the table, which is
	// little-endian bytes in cell order) at a time, from a copy padded with zeros so that a read
	// may run past its end.
	void readStates(CellCheckScratch& scratch) const {
		constexpr uint32_t CHUNK_CELLS = 32;
		constexpr std::size_t PADDING = 2 * sizeof(uint64_t);

		const uint32_t bandsY = _layout.bandsY;
		const std::size_t tableBytes = std::size_t(layout::cellTexels(_layout.bandsX * bandsY)) * BAND_TEXEL_BYTES;
		const auto load = [&](std::size_t byte) {
			uint64_t v;

			std::memcpy(&v, scratch.table.data() + byte, sizeof(v));

			return v;
		};

		scratch.table.resize(tableBytes + PADDING);
		std::memcpy(scratch.table.data(), _block.bytes(std::size_t(_layout.cellBase) * layout::CHANNELS), tableBytes);
		std::memset(scratch.table.data() + tableBytes, 0, PADDING);
		scratch.constant.reset(_layout.bandsX, bandsY);
		scratch.full.reset(_layout.bandsX, bandsY);

		for(uint32_t bx = 0; bx < _layout.bandsX; bx++) {
			for(uint32_t by = 0; by < bandsY; by += CHUNK_CELLS) {
				const std::size_t bit = 2 * (std::size_t(bx) * bandsY + by);
				const auto shift = uint32_t(bit % 8);
				const uint64_t pairs = shift ? load(bit / 8) >> shift | load(bit / 8 + 8) << (64 - shift) : load(bit / 8);
				const uint32_t cells = std::min(CHUNK_CELLS, bandsY - by);
				const uint64_t valid = cells == CHUNK_CELLS ? 0xFFFFFFFFu : (uint64_t(1) << cells) - 1;
				const uint32_t at = by % CellMask::WORD_BITS;

				scratch.constant.column(bx)[by / CellMask::WORD_BITS] |= (evenBits(pairs) & valid) << at;
				scratch.full.column(bx)[by / CellMask::WORD_BITS] |= (evenBits(pairs >> 1) & valid) << at;
			}
		}
	}

	// The references of a list as bytes, read with reference(list, i): no member loads per entry.
	const uint8_t* listBytes(const Header& h) const { return _block.bytes(std::size_t(h.offset) * layout::CHANNELS); }

	static uint32_t reference(const uint8_t* list, uint32_t i) {
		uint16_t ref;

		std::memcpy(&ref, list + 2 * std::size_t(i), sizeof(ref));

		return ref;
	}

	Curve curve(uint32_t ref) const {
		float t[6];

		std::memcpy(t, _curves + std::size_t(ref) * CURVE_TEXEL_BYTES, 4 * sizeof(float));
		std::memcpy(t + 4, _curves + (std::size_t(ref) + 1) * CURVE_TEXEL_BYTES, 2 * sizeof(float));

		return {t[0], t[1], t[2], t[3], t[4], t[5]};
	}

	// The cells the listed curves reach: a curve in a column's list reaches that column's cells
	// in the rows whose lists hold it. `Words`: the words per column when fixed at compile time
	// (1, up to 64 rows: most shapes, whose inner loops then vanish), else 0.
	template<uint32_t Words>
	void markReached(CellCheckScratch& scratch) const {
		const uint32_t bandsY = _layout.bandsY;
		const uint32_t words = Words ? Words : CellMask::wordsFor(bandsY);

		scratch.rows.assign(std::size_t(_layout.curveTexels) * words, 0);
		scratch.inColumns.assign(_layout.curveTexels, 0);
		scratch.lineRows.assign(_layout.curveTexels, UNKNOWN_ROW);
		scratch.reached.reset(_layout.bandsX, bandsY);

		// Locals, not members: the byte stores below could alias members and force reloads.
		uint64_t* rows = scratch.rows.data();
		uint8_t* inColumns = scratch.inColumns.data();
		uint16_t* lineRows = scratch.lineRows.data();

		for(uint32_t by = 0; by < bandsY; by++) {
			const Header h = storedHeader(by);
			const uint8_t* list = listBytes(h);
			const uint64_t bit = uint64_t(1) << (by % CellMask::WORD_BITS);

			for(uint32_t i = 0; i < h.count; i++) rows[std::size_t(reference(list, i)) * words + by / CellMask::WORD_BITS] |= bit;
		}

		for(uint32_t bx = 0; bx < _layout.bandsX; bx++) {
			const Header h = storedHeader(bandsY + bx);
			const uint8_t* list = listBytes(h);
			uint64_t* column = scratch.reached.column(bx).data();

			for(uint32_t i = 0; i < h.count; i++) {
				const uint32_t ref = reference(list, i);
				const uint64_t* refRows = rows + std::size_t(ref) * words;
				uint64_t any = 0;

				inColumns[ref] = 1;

				for(uint32_t w = 0; w < words; w++) {
					const uint64_t r = refRows[w];

					column[w] |= r;
					any |= r;
				}

				// A horizontal line is left out of the row lists: it reaches the row its y lies in.
				if(any == 0) {
					uint16_t& row = lineRows[ref];

					if(row == UNKNOWN_ROW) {
						const Curve c = curve(ref);

						row = c.y1 == c.y2 && c.y2 == c.y3 ? static_cast<uint16_t>(bandOf(_y, c.y1)) : NOT_A_LINE;
					}

					if(row != NOT_A_LINE) scratch.reached.set(bx, row);
				}
			}
		}

		// A vertical line is left out of the column lists: it reaches the column its x lies in.
		for(uint32_t ref = 0; ref < _layout.curveTexels; ref++) {
			const uint64_t* refRows = rows + std::size_t(ref) * words;

			if(inColumns[ref] || std::all_of(refRows, refRows + words, [](uint64_t w) { return w == 0; })) continue;

			const Curve c = curve(ref);

			if(c.x1 == c.x2 && c.x2 == c.x3) {
				uint64_t* column = scratch.reached.column(bandOf(_x, c.x1)).data();

				for(uint32_t w = 0; w < words; w++) column[w] |= refRows[w];
			}
		}
	}

	// Header h of the block, whose headers are checked.
	Header storedHeader(uint32_t h) const { return headerInBlock(_block, _layout.headerBase, h); }

	const Shape& _shape;
	const BlockReader& _block;
	const BandBlockLayout& _layout;
	const AxisBands& _x;
	const AxisBands& _y;
	const uint8_t* _curves;
};

} // namespace

BandBlockError::BandBlockError(const Shape& shape, std::string field, std::string problem, const std::string& context)
	: std::invalid_argument(fieldMessage(shape, field, problem, context)), _shapeIndex(shape.index), _field(std::move(field)), _problem(std::move(problem)) {}

std::string textureProblem(const Atlas::TextureData& texture, Atlas::TextureFormat format, const char* name) {
	const std::string what = std::string("the ") + name + " texture ";

	if(texture.format != format) return what + "has the wrong format";
	if(texture.width == 0 || (texture.width & (texture.width - 1)) != 0) return what + "width " + std::to_string(texture.width) + " is not a power of two";
	if(texture.bytes.size() != std::size_t(texture.width) * texture.height * texelBytes(format))
		return what + "holds " + std::to_string(texture.bytes.size()) + " bytes, not " + std::to_string(texture.width) + " x " +
			std::to_string(texture.height) + " texels";

	return {};
}

BandBlockLayout decodeBandBlock(const Shape& s, const Atlas::TextureData& curveTexture, const Atlas::TextureData& bandTexture,
	CellTables cellTables) {
	checkFrame(s);
	checkBandParameters(s);
	checkPositions(s, curveTexture, bandTexture);

	BandBlockLayout out;

	out.blockBase = std::size_t(s.bandTexY) * bandTexture.width + s.bandTexX;
	out.curveBase = std::size_t(s.curveTexY) * curveTexture.width + s.curveTexX;

	const BlockReader block(s, bandTexture, out.blockBase);

	out.tableX = layout::tableXStart(s.bandIndirectY);
	out.headerBase = layout::headerStart(s.bandIndirectX, s.bandIndirectY);

	const AxisBands y = axisOf(block, s, false, 0);
	const AxisBands x = axisOf(block, s, true, out.tableX);

	out.bandsX = x.count;
	out.bandsY = y.count;

	const uint32_t headers = out.bandsY + out.bandsX;
	// Reference r reads curve texels r and r + 1 from the shape's first curve texel.
	const std::size_t curveTexelsLeft = std::size_t(curveTexture.width) * curveTexture.height - out.curveBase;
	std::size_t texels = out.headerBase + layout::headerTexels(headers);
	bool referenced = false;
	uint32_t largest = 0;

	const uint32_t inside = block.headersInside(out.headerBase, headers);

	for(uint32_t h = 0; h < inside; h++) {
		const Header list = headerInBlock(block, out.headerBase, h);

		if(list.count == 0) continue;

		const uint32_t listLargest = block.largestReference(h, list.count, list.offset);

		if(std::size_t(listLargest) + 2 > curveTexelsLeft)
			fail(s, "", "band header " + std::to_string(h) + " references curve " + std::to_string(listLargest) +
				", which reads past the curve texture (" + std::to_string(curveTexelsLeft) + " texels from curve_tex_x/y)");

		referenced = true;
		largest = std::max(largest, listLargest);
		texels = std::max(texels, std::size_t(list.offset) + (list.count + layout::REFS_PER_TEXEL - 1) / layout::REFS_PER_TEXEL);
	}

	// The first header past the block fails here, after the lists before it were checked.
	if(inside < headers) header(block, out.headerBase, inside);

	out.curveTexels = referenced ? largest + 2 : 0;

	if(s.bandCells) {
		const uint32_t cells = out.bandsX * out.bandsY;

		out.cellBase = layout::cellTableStart(s.bandIndirectX, s.bandIndirectY, out.bandsX, out.bandsY);

		const int64_t bad = block.firstInvalidCell(out.cellBase, cells);

		if(bad >= 0) fail(s, "band_cells", "cell " + std::to_string(bad) + " of the cell table holds the unknown state 2");

		texels = std::max(texels, std::size_t(out.cellBase) + layout::cellTexels(cells));
	}

	out.texels = static_cast<uint32_t>(texels);

	if(s.bandCells && cellTables == CellTables::Check) CellTableCheck(s, block, out, x, y, curveTexture).run();

	return out;
}

} // namespace slughorn
