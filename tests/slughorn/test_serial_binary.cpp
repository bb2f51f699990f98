// The compact parts of atlas files: curve runs (exact int16 or float32 coordinates), uniform
// splits left out, the .slugb shape table, and the per-shape checks against the textures.

#include <gtest/gtest.h>

#include <cstring>
#include <vector>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include <slughorn/freetype.hpp>
#include <slughorn/serial.hpp>

#include "atlas_equality.hpp"
#include "feature_atlas.hpp"
#include "one_cpu.hpp"
#include "serial_strings.hpp"
#include "test_shapes.hpp"

using namespace slughorn;
namespace serial = slughorn::serial;

namespace {

using test::fromString;
using test::toBinary;
using test::toJSON;

std::string readError(const std::string& bytes) {
	return test::readError(bytes, "bad.slugb");
}

bool contains(const std::string& text, const std::string& fragment) {
	return text.find(fragment) != std::string::npos;
}

// A .slugb file with its JSON chunk parsed, to edit bytes of one bufferView.
struct BinaryFile {
	std::string bytes;
	nlohmann::json json;
	std::size_t bin = 0;

	explicit BinaryFile(const Atlas& atlas): bytes(toBinary(atlas)) {
		uint32_t jsonLength = 0;

		std::memcpy(&jsonLength, bytes.data() + 12, 4);
		json = nlohmann::json::parse(bytes.substr(20, jsonLength));
		bin = 20 + jsonLength + 8;
	}

	// The file offset of byte `at` of the bufferView the root field `view` refers to.
	std::size_t offset(const char* view, std::size_t at = 0) const {
		return bin + json["bufferViews"][json[view].get<std::size_t>()]["byteOffset"].get<std::size_t>() + at;
	}

	template<typename T>
	std::string with(std::size_t at, T value) const {
		std::string edited = bytes;

		std::memcpy(edited.data() + at, &value, sizeof(T));

		return edited;
	}

	template<typename T>
	T get(std::size_t at) const {
		T value;

		std::memcpy(&value, bytes.data() + at, sizeof(T));

		return value;
	}
};

// Every coordinate bit of every shape, compared as bits (so -0 and +0 differ).
void expectSameCurveBits(const Atlas& a, const Atlas& b) {
	ASSERT_EQ(a.shapes().size(), b.shapes().size());

	for(std::size_t i = 0; i < a.shapes().size(); i++) {
		const Curves& x = a.shapes()[i].curves;
		const Curves& y = b.shapes()[i].curves;

		ASSERT_EQ(x.size(), y.size()) << a.shapes()[i].key;

		// An empty shape's data() may be null, which memcmp may not be given even for 0 bytes.
		if(!x.empty()) {
			EXPECT_EQ(std::memcmp(x.data(), y.data(), x.size() * sizeof(Curve)), 0) << a.shapes()[i].key;
		}
	}
}

// The parts restore() takes, as `atlas` holds them.
Atlas::BuiltParts partsOf(const Atlas& atlas) {
	Atlas::BuiltParts parts;

	parts.width = atlas.width();
	parts.shapes = atlas.shapes();
	parts.gradients = atlas.gradients();
	parts.textures = atlas.textures();
	parts.stats = atlas.getPackingStats();

	for(const Key& key : atlas.compositeKeys()) parts.composites.emplace_back(key, *atlas.getComposite(key));

	return parts;
}

// `file` with its JSON chunk replaced by `json` (padded with spaces, lengths updated).
std::string withJsonChunk(const std::string& file, std::string json) {
	uint32_t oldLength = 0;

	std::memcpy(&oldLength, file.data() + 12, 4);
	json.resize((json.size() + 3) / 4 * 4, ' ');

	std::string out = file.substr(0, 20) + json + file.substr(20 + oldLength);
	const auto total = static_cast<uint32_t>(out.size());
	const auto length = static_cast<uint32_t>(json.size());

	std::memcpy(out.data() + 8, &total, 4);
	std::memcpy(out.data() + 12, &length, 4);

	return out;
}

Atlas::ShapeInfo given(Curves curves) {
	Atlas::ShapeInfo info;

	info.curves = std::move(curves);
	info.autoMetrics = false;

	return info;
}

} // namespace

TEST(SerialBinary, CurveRunsKeepEveryBitOfEveryCoding) {
	Atlas atlas(64);

	// Font units / 2048 (the int16 coding), two contours (two runs).
	atlas.addShape("dyadic", given(test::joined(test::rectangle(0.125, 0, 0.5, 0.75), test::rectangle(0.25, 0.25, 0.375, 0.5))));
	// Decimal fractions need float32.
	atlas.addShape("decimal", given(test::circle(0.5, 0.5, 0.3, 7)));

	// A negative zero would come back as +0 from an integer: float32.
	Curves signedZero = test::rectangle(0, 0, 1, 1);

	signedZero[0].x1 = -0.0f;
	signedZero.back().x3 = -0.0f;
	atlas.addShape("signed zero", given(signedZero));
	// Too large for int16, and too fine for 2^-63.
	atlas.addShape("large", given(test::rectangle(20000.5, 0, 20001, 1)));
	atlas.addShape("tiny", given(test::rectangle(0, 0, 1e-30, 1e-30)));
	// Curves that do not share endpoints: one run each.
	atlas.addShape("loose", given({test::line(0, 0, 1, 0), test::line(1, 0.5, 0, 0.5), test::line(0, 1, 1, 1)}));
	atlas.build();

	// Segment header (curves, runs, coding): "dyadic" has 8 curves in 2 runs, 18 int16 points.
	const BinaryFile binary(atlas);
	const std::size_t segment1 = binary.offset("curves", 12 + 2 * 4 + 18 * 4);

	EXPECT_EQ(binary.get<uint32_t>(binary.offset("curves", 4)), 2u);
	EXPECT_EQ(binary.get<uint32_t>(binary.offset("curves", 8)), 4u);
	EXPECT_EQ(binary.get<uint32_t>(segment1 + 8), 0xFFFFFFFFu);

	for(const std::string& file : {toBinary(atlas), toJSON(atlas)}) {
		const Atlas read = fromString(file);

		test::expectSameAtlas(atlas, read);
		expectSameCurveBits(atlas, read);
		EXPECT_EQ(file.front() == '{' ? toJSON(read) : toBinary(read), file);
	}
}

TEST(SerialBinary, ManyUniformBandsRoundTrip) {
	Atlas atlas(256);
	Atlas::ShapeInfo info = given(test::circle(0.5, 0.5, 0.45, 64));

	info.numBandsX = 100;
	info.numBandsY = Atlas::MAX_BANDS;
	atlas.addShape('O', info);
	atlas.build();
	ASSERT_EQ(atlas.shapes()[0].splitsY.size(), Atlas::MAX_BANDS - 1);
	// Reading checks its 100 x 256 cell table (four mask words per column).
	ASSERT_TRUE(atlas.shapes()[0].bandCells);

	for(const std::string& file : {toBinary(atlas), toJSON(atlas)}) test::expectSameAtlas(atlas, fromString(file));

	// Uniform splits are rebuilt, not stored; explicit ones (the feature atlas's "ring") are kept.
	EXPECT_FALSE(contains(toJSON(atlas), "splits_y"));
	EXPECT_TRUE(contains(toJSON(test::featureAtlas()), "splits_x"));
}

TEST(SerialBinary, ShapeTableErrorsNameTheShapeTheFieldAndTheValue) {
	const BinaryFile file(test::featureAtlas());
	const std::size_t record0 = file.offset("shapes");
	// Record layout (FORMAT.md): band_tex_x at 4, flags at 12, advance at 16; 72 bytes each.
	const std::string position = readError(file.with<uint16_t>(record0 + 4, 600));

	EXPECT_TRUE(contains(position, "'bad.slugb': shapes[0].band_tex_x: is 600: the band block is outside the band texture (width 64)")) << position;

	const std::string flags = readError(file.with<uint8_t>(record0 + 72 + 13, 1));

	EXPECT_TRUE(contains(flags, "shapes[1].flags: is followed by non-zero reserved bytes")) << flags;

	const std::string advance = readError(file.with<float>(record0 + 2 * 72 + 16, std::numeric_limits<float>::infinity()));

	EXPECT_TRUE(contains(advance, "shapes[2].advance: is inf, not a finite single-precision number")) << advance;

	const std::string frame = readError(file.with<float>(record0 + 52, -1.0f));

	EXPECT_TRUE(contains(frame, "shapes[0].frame_size: is -1.000000, not a finite number > 0")) << frame;

	// A name longer than the bytes left: "ring" is shapes[1].
	const std::string name = readError(file.with<uint32_t>(record0 + 72, 1000));

	EXPECT_TRUE(contains(name, "bufferViews[3]: a name needs 1000 bytes")) << name;

	// The stored splits follow the records; the first is the ring's first splits_x (the square's
	// direct axes store none).
	const Atlas atlas = test::featureAtlas();

	ASSERT_FALSE(atlas.shapes()[0].bandIndirectX || atlas.shapes()[0].bandIndirectY);
	ASSERT_FALSE(atlas.shapes()[1].splitsX.empty());

	const std::string split = readError(file.with<float>(record0 + 72 * atlas.shapes().size(), 1.5f));

	EXPECT_TRUE(contains(split, "shapes[1].splits_x[0]: is 1.500000, outside (0, 1)")) << split;
}

TEST(SerialBinary, CurveRunErrorsSayWhichShapeAndWhatIsWrong) {
	const BinaryFile file(test::featureAtlas());
	const std::size_t segment0 = file.offset("curves");
	const std::string lyingCount = readError(file.with<uint32_t>(segment0, 4000000000u));

	EXPECT_TRUE(contains(lyingCount, "'bad.slugb': bufferViews[2]: shape 0: 4000000000 curves cannot fit")) << lyingCount;

	const std::string coding = readError(file.with<uint32_t>(segment0 + 8, 64));

	EXPECT_TRUE(contains(coding, "shape 0: coding 64 is neither an exponent in [0, 63]")) << coding;

	const std::string runs = readError(file.with<uint32_t>(segment0 + 12, 3));

	EXPECT_TRUE(contains(runs, "shape 0: the run lengths add up to 3, not its 4 curves")) << runs;
}

TEST(SerialBinary, BandBlocksAndCurveReferencesAreCheckedAgainstTheTextures) {
	const Atlas atlas = test::featureAtlas();
	const BinaryFile file(atlas);
	const Shape& square = atlas.shapes()[0];
	const Shape& ring = atlas.shapes()[1];
	const std::size_t band = file.offset("band_texture");
	const auto texel = [&](const Shape& s) { return band + 8 * (std::size_t(s.bandTexY) * atlas.width() + s.bandTexX); };

	ASSERT_FALSE(square.bandIndirectX || square.bandIndirectY);
	ASSERT_TRUE(ring.bandIndirectX);

	// Header 0 of the square: (count, offset) in the first two channels of its first texel.
	const std::string list = readError(file.with<uint16_t>(texel(square) + 2, 65535));

	EXPECT_TRUE(contains(list, "shapes[0]: band header 0 lists")) << list;
	EXPECT_TRUE(contains(list, "at block texel 65535, past the band texture or the block limit")) << list;

	const uint16_t listTexel = file.get<uint16_t>(texel(square) + 2);
	const std::string reference = readError(file.with<uint16_t>(texel(square) + 8 * listTexel, 60000));

	EXPECT_TRUE(contains(reference, "shapes[0]: band header 0 references curve 60000, which reads past the curve texture")) << reference;

	// The ring's X table follows its Y table when it has one.
	const std::size_t tableX = texel(ring) + (ring.bandIndirectY ? 64 : 0);
	const std::string table = readError(file.with<uint16_t>(tableX, 5));

	EXPECT_TRUE(contains(table, "shapes[1]: the X indirection table is not a run of consecutive bands from 0 (slot 0 holds 5)")) << table;

	// The ring's cell table follows its 4 + 3 band headers (4 texels); 2 bits per cell, and
	// 0b10 means nothing.
	ASSERT_TRUE(ring.bandCells);

	const std::string cells = readError(file.with<uint16_t>(tableX + 8 * (8 + 4), 0xAAAA));

	EXPECT_TRUE(contains(cells, "shapes[1].band_cells: cell 0 of the cell table holds the unknown state 2")) << cells;
}

// The cell table is checked against the band lists on read: a cell that a curve reaches may not
// be stored as constant, and a constant cell must hold the fill of its winding number.
TEST(SerialBinary, TamperedCellTablesAreRefusedByField) {
	const Atlas atlas = test::featureAtlas();
	const BinaryFile file(atlas);
	const Shape& ring = atlas.shapes()[1];
	// The ring's 4 x 3 cells follow its X table (8 texels) and 7 headers (4 texels): cells 0..7
	// in channel 0, 8..11 in channel 1.
	const std::size_t table = file.offset("band_texture", 8 * (std::size_t(ring.bandTexY) * atlas.width() + ring.bandTexX + 8 + 4));
	const uint32_t states = file.get<uint16_t>(table) | uint32_t(file.get<uint16_t>(table + 2)) << 16;
	const auto state = [&](uint32_t cell) { return states >> (2 * cell) & 3u; };
	const auto withState = [&](uint32_t cell, uint32_t value) {
		const uint32_t edited = (states & ~(3u << (2 * cell))) | value << (2 * cell);

		return file.with<uint32_t>(table, edited);
	};

	ASSERT_TRUE(ring.bandIndirectX && !ring.bandIndirectY && ring.bandCells);
	ASSERT_EQ(ring.bandMaxY + 1, 3u);

	uint32_t crossed = 12;
	uint32_t constant = 12;

	for(uint32_t cell = 12; cell-- > 0;) (state(cell) == 0 ? crossed : constant) = cell;

	ASSERT_LT(crossed, 12u);
	ASSERT_LT(constant, 12u);

	const std::string reached = readError(withState(crossed, 3));

	EXPECT_TRUE(contains(reached, "shapes[1].band_cells: cell " + std::to_string(crossed) + " (band x " + std::to_string(crossed / 3) + ", band y " +
		std::to_string(crossed % 3) + ") is stored as constant, but a curve of its bands' lists reaches it")) << reached;

	// Every constant cell flipped (each group stays uniform): the first one, a group start, is
	// checked against the winding number at its center.
	uint32_t flipped = states;

	for(uint32_t cell = 0; cell < 12; cell++)
		if(state(cell) != 0) flipped ^= 2u << (2 * cell);

	const std::string winding = readError(file.with<uint32_t>(table, flipped));

	EXPECT_TRUE(contains(winding, "shapes[1].band_cells: cell " + std::to_string(constant) + " is stored as constant coverage " +
		std::to_string((state(constant) >> 1) ^ 1) + ", but the winding number at its center gives coverage " + std::to_string(state(constant) >> 1))) << winding;
}

TEST(SerialBinary, IndirectAxesMustAddressAllSlots) {
	const std::string json = toJSON(test::featureAtlas());
	const std::size_t at = json.find("\"band_indirect_x\": false");

	ASSERT_NE(at, std::string::npos);

	std::string edited = json;

	edited.replace(at, 24, "\"band_indirect_x\": true ");

	const std::string message = readError(edited);

	EXPECT_TRUE(contains(message, "shapes[0].band_max_x: is ")) << message;
	EXPECT_TRUE(contains(message, "but an indirect axis addresses 32 slots (31)")) << message;
}

TEST(SerialBinary, TheCurveTextureIsRebuiltFromTheCurves) {
	const Atlas atlas = test::featureAtlas();
	const std::string binary = toBinary(atlas);

	EXPECT_FALSE(contains(binary, "RGBA32F"));
	EXPECT_EQ(fromString(binary).getCurveTextureData(), atlas.getCurveTextureData());

	// An atlas whose curve texture is not the documented packing of its curves cannot be written.
	Atlas::BuiltParts parts = partsOf(atlas);

	parts.textures.curveTexture.bytes[0] ^= 1;

	const Atlas altered = Atlas::restore(std::move(parts));

	EXPECT_THROW(toBinary(altered), std::logic_error);
	EXPECT_THROW(toJSON(altered), std::logic_error);
}

// A .slugb file carries the digest of its width and bufferViews. A changed byte that every other
// check accepts (a gradient ramp texel here) is refused by it; a file without one (written before
// it existed) reads with every check; the cell tables of a file whose digest matches are trusted.
TEST(SerialBinary, TheContentDigestCatchesChangedBytes) {
	const Atlas atlas = test::featureAtlas();
	const BinaryFile file(atlas);
	const std::string digest = file.json.value("content_digest", "");

	ASSERT_EQ(digest.size(), 16u);
	EXPECT_EQ(digest.find_first_not_of("0123456789abcdef"), std::string::npos) << digest;
	EXPECT_FALSE(contains(toJSON(atlas), "content_digest"));

	const std::size_t ramp = file.offset("gradient_texture", 4 * 256 + 4 * 17);
	const std::string changed = readError(file.with<uint8_t>(ramp, uint8_t(file.get<uint8_t>(ramp) ^ 0x40)));

	EXPECT_TRUE(contains(changed, "content_digest: is '" + digest + "', but the file's width and bufferViews give '")) << changed;
	EXPECT_TRUE(contains(changed, "': its bytes changed after it was written")) << changed;

	nlohmann::json without = file.json;

	without.erase("content_digest");

	const std::string old = withJsonChunk(file.bytes, without.dump());
	const Atlas read = fromString(old);

	test::expectSameAtlas(atlas, read);
	EXPECT_EQ(toBinary(read), file.bytes);

	nlohmann::json number = file.json;

	number["content_digest"] = 7;
	EXPECT_TRUE(contains(readError(withJsonChunk(file.bytes, number.dump())), "content_digest: ")) << readError(withJsonChunk(file.bytes, number.dump()));

	// What the digest lets a reader leave out: a cell table that contradicts its lists.
	Atlas::BuiltParts parts = partsOf(atlas);
	const Shape& ring = atlas.shapes()[1];
	const std::size_t table = 8 * (std::size_t(ring.bandTexY) * atlas.width() + ring.bandTexX + 8 + 4);

	ASSERT_TRUE(ring.bandCells);

	for(std::size_t i = 0; i < 4; i++) parts.textures.bandTexture.bytes[table + i] = 0xFF;

	EXPECT_THROW(Atlas::restore(parts), std::invalid_argument);
	parts.checkCellTables = false;
	EXPECT_NO_THROW(Atlas::restore(std::move(parts)));
}

#if defined(__linux__)
// A read checks and decodes its shapes in chunks of about equal curve counts, one per CPU (the
// charmap's 141,000 curves make several wherever there are CPUs for them): it gives what a read
// in one chunk gives, bit for bit, and of two bad shapes in different chunks names the first,
// whatever the CPU count.
TEST(SerialBinary, AReadInChunksGivesWhatOneChunkGives) {
	Atlas atlas;

	freetype::loadAllFontGlyphs(SLUGHORN_DATA_DIR "/DejaVuSans.ttf", atlas);
	atlas.build();

	const BinaryFile file(atlas);
	const auto onOneCpu = [](const auto& read) {
		const test::OneCpu one;

		EXPECT_TRUE(one.pinned());

		return read();
	};
	const Atlas one = onOneCpu([&] { return fromString(file.bytes); });
	const Atlas chunked = fromString(file.bytes);

	EXPECT_EQ(one.getCurveTextureData(), chunked.getCurveTextureData());
	EXPECT_EQ(one.getBandTextureData(), chunked.getBandTextureData());
	EXPECT_EQ(chunked.getCurveTextureData(), atlas.getCurveTextureData());
	expectSameCurveBits(atlas, one);
	expectSameCurveBits(atlas, chunked);

	const std::size_t shapes = atlas.shapes().size();
	const std::size_t early = 100;
	const std::size_t late = shapes - 100;
	const auto expectFirstNamed = [&](const std::string& bytes, const std::string& first) {
		const std::string error = readError(bytes);

		EXPECT_EQ(onOneCpu([&] { return readError(bytes); }), error);
		EXPECT_TRUE(contains(error, first)) << error;
	};

	// A run of no curves: each shape's segment is its three header words, its run lengths, then
	// its points (int16 pairs, or float32 pairs in coding 0xFFFFFFFF).
	std::string runs = file.bytes;
	std::size_t at = file.offset("curves");

	for(std::size_t s = 0; s <= late; s++) {
		const auto curves = file.get<uint32_t>(at);
		const auto runCount = file.get<uint32_t>(at + 4);
		const auto coding = file.get<uint32_t>(at + 8);

		if(s == early || s == late) {
			ASSERT_GT(runCount, 0u) << s;
			std::memset(runs.data() + at + 12, 0, 4);
		}

		at += 12 + 4 * std::size_t(runCount) + (std::size_t(runCount) + 2 * std::size_t(curves)) * (coding == 0xFFFFFFFFu ? 8 : 4);
	}

	expectFirstNamed(runs, "shape " + std::to_string(early) + ": run 0 has no curves");

	// A band list entry changed to another curve (a texel the charmap's texture has: the cell
	// table's check is what refuses it), in the first shapes from `early` and from `late` with a
	// cell table whose band headers start the block (no indirection tables) and list curves.
	std::string lists = file.bytes;
	const std::size_t band = file.offset("band_texture");
	std::vector<std::size_t> tampered;

	for(const std::size_t from : {early, late}) {
		for(std::size_t s = from; s < shapes; s++) {
			const Shape& shape = atlas.shapes()[s];
			const std::size_t texel = band + 8 * (std::size_t(shape.bandTexY) * atlas.width() + shape.bandTexX);

			if(!shape.bandCells || shape.bandIndirectX || shape.bandIndirectY || file.get<uint16_t>(texel) == 0) continue;

			const std::size_t list = band + 8 * (std::size_t(shape.bandTexY) * atlas.width() + shape.bandTexX + file.get<uint16_t>(texel + 2));
			const uint16_t past = 60000;

			std::memcpy(lists.data() + list, &past, sizeof past);
			tampered.push_back(s);

			break;
		}
	}

	ASSERT_EQ(tampered.size(), 2u);
	expectFirstNamed(lists, "'bad.slugb': shapes[" + std::to_string(tampered[0]) + "].band_cells: ");
}
#endif
