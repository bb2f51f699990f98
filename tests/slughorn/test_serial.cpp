#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <tuple>

#include <slughorn/render.hpp>
#include <slughorn/serial.hpp>

#include "atlas_equality.hpp"
#include "feature_atlas.hpp"
#include "serial_strings.hpp"

using namespace slughorn;
namespace serial = slughorn::serial;

namespace {

using test::fromString;
using test::toBinary;
using test::toJSON;

std::string readError(const std::string& bytes) {
	return test::readError(bytes, "bad.file");
}

void putU32(std::string& bytes, std::size_t at, uint32_t value) {
	for(int i = 0; i < 4; i++) bytes[at + std::size_t(i)] = static_cast<char>((value >> (8 * i)) & 0xFF);
}

// Replaces the first occurrence of `from` (which must exist) by `to`.
std::string replaced(std::string text, const std::string& from, const std::string& to) {
	const std::size_t at = text.find(from);

	EXPECT_NE(at, std::string::npos) << from;

	return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

bool contains(const std::string& text, const std::string& fragment) {
	return text.find(fragment) != std::string::npos;
}

} // namespace

TEST(Serial, JsonRoundTripKeepsEveryFieldAndRewritesIdentically) {
	const Atlas atlas = test::featureAtlas();
	const std::string first = toJSON(atlas);

	ASSERT_EQ(first.front(), '{');

	const Atlas read = fromString(first);

	test::expectSameAtlas(atlas, read);
	EXPECT_EQ(toJSON(read), first);
}

TEST(Serial, BinaryRoundTripKeepsEveryFieldAndRewritesIdentically) {
	const Atlas atlas = test::featureAtlas();
	const std::string first = toBinary(atlas);

	ASSERT_EQ(first.substr(0, 4), "SLUG");
	EXPECT_EQ(first.size() % 4, 0u);

	const Atlas read = fromString(first);

	test::expectSameAtlas(atlas, read);
	EXPECT_EQ(toBinary(read), first);
	// Each form converts to the other without loss.
	EXPECT_EQ(toJSON(read), toJSON(atlas));
}

// An empty shape packed after a curve texture that ends exactly on a row boundary sits just
// past the last texel; the atlas still reads back (it once could not).
TEST(Serial, EmptyShapeAtTheEndOfAFullRowRoundTrips) {
	Atlas atlas(16);
	Atlas::ShapeInfo fifteen;
	Atlas::ShapeInfo space;

	// One closed run of 15 curves: 16 texels, exactly one row of a 16-wide texture.
	for(int i = 0; i < 15; i++) {
		const double a0 = 2 * 3.14159265358979 * i / 15;
		const double a1 = 2 * 3.14159265358979 * (i + 1) / 15;

		fifteen.curves.push_back({cv(std::cos(a0)), cv(std::sin(a0)), cv(0.5 * (std::cos(a0) + std::cos(a1))), cv(0.5 * (std::sin(a0) + std::sin(a1))), cv(std::cos(a1)), cv(std::sin(a1))});
	}

	for(int i = 0; i < 15; i++) fifteen.curves[std::size_t(i)].x1 = fifteen.curves[std::size_t((i + 14) % 15)].x3, fifteen.curves[std::size_t(i)].y1 = fifteen.curves[std::size_t((i + 14) % 15)].y3;

	space.advance = 0.3f;
	ASSERT_TRUE(atlas.addShape(Key("ring"), fifteen));
	ASSERT_TRUE(atlas.addShape(Key(' '), space));
	atlas.build();

	const Atlas read = fromString(toBinary(atlas));

	test::expectSameAtlas(atlas, read);
	EXPECT_EQ(toBinary(read), toBinary(atlas));
	EXPECT_EQ(fromString(toJSON(atlas)).shapes().size(), 2u);
	// The CPU renderer reads nothing for it.
	EXPECT_EQ(render::decode(read, Key(' ')).renderSampleBanded(0.1f, 0.1f).fill, 0.0f);
}

TEST(Serial, ReadAtlasRendersWithoutABackend) {
	const Atlas atlas = test::featureAtlas();
	const Atlas read = fromString(toBinary(atlas));

	for(const Key& key : {Key('A'), Key("ring"), Key(0x2605u)}) {
		const render::Grid expected = render::decode(atlas, key).renderGrid(24, 24);
		const render::Grid actual = render::decode(read, key).renderGrid(24, 24);

		EXPECT_EQ(actual.pixels, expected.pixels) << key;
	}
}

TEST(Serial, FilesChooseTheFormatByExtension) {
	const Atlas atlas = test::featureAtlas();
	const std::string json = testing::TempDir() + "serial_features.slug";
	const std::string binary = testing::TempDir() + "serial_features.SLUGB";

	serial::write(atlas, json);
	serial::write(atlas, binary);

	std::ifstream jsonFile(json, std::ios::binary);
	std::ifstream binaryFile(binary, std::ios::binary);

	EXPECT_EQ(jsonFile.get(), '{');
	EXPECT_EQ(binaryFile.get(), 'S');
	test::expectSameAtlas(atlas, serial::read(json));
	test::expectSameAtlas(atlas, serial::read(binary));

	std::ifstream stream(binary, std::ios::binary);

	test::expectSameAtlas(atlas, serial::read(stream, binary));
}

namespace {

// A stream buffer that cannot seek and hands out its bytes one at a time, like a pipe.
class PipeBuffer : public std::streambuf {
public:
	explicit PipeBuffer(std::string bytes): _bytes(std::move(bytes)) {}

protected:
	int_type underflow() override { return _at < _bytes.size() ? traits_type::to_int_type(_bytes[_at]) : traits_type::eof(); }
	int_type uflow() override { return _at < _bytes.size() ? traits_type::to_int_type(_bytes[_at++]) : traits_type::eof(); }

private:
	std::string _bytes;
	std::size_t _at = 0;
};

} // namespace

TEST(Serial, StreamsAreReadFromWhereTheyStandWhetherOrNotTheyCanSeek) {
	const Atlas atlas = test::featureAtlas();
	std::istringstream prefixed("junk" + toBinary(atlas));

	prefixed.ignore(4);
	test::expectSameAtlas(atlas, serial::read(prefixed, "prefixed"));

	// Past the first 64 KiB chunk, so that the buffer grows.
	const std::string json = toJSON(atlas) + std::string(100000, ' ');
	PipeBuffer pipe(json);
	std::istream piped(&pipe);

	ASSERT_GT(json.size(), std::size_t(1) << 16);
	test::expectSameAtlas(atlas, serial::read(piped, "piped"));

	// A directory opens as a file on some systems and reports an absurd length.
	EXPECT_THROW(serial::read(testing::TempDir()), serial::ReadError);
}

TEST(Serial, WriteRefusesWhatItCannotWrite) {
	Atlas unbuilt;

	EXPECT_THROW(serial::write(unbuilt, testing::TempDir() + "x.slug"), std::logic_error);
	EXPECT_THROW(serial::write(test::featureAtlas(), testing::TempDir() + "x.json"), std::invalid_argument);

	try {
		serial::write(test::featureAtlas(), "/nonexistent/dir/x.slugb");
		ADD_FAILURE() << "no exception";
	} catch(const std::runtime_error& error) {
		EXPECT_TRUE(contains(error.what(), "'/nonexistent/dir/x.slugb'")) << error.what();
	}

	Atlas badName;

	badName.addShape(std::string("\xC3"), {});
	badName.build();
	EXPECT_THROW(toJSON(badName), std::invalid_argument);
}

TEST(Serial, ErrorsNameTheFileTheFieldAndTheValue) {
	const std::string json = toJSON(test::featureAtlas());
	const std::string message = readError(replaced(json, "\"band_tex_x\": 0", "\"band_tex_x\": 600"));

	EXPECT_TRUE(contains(message, "'bad.file'")) << message;
	EXPECT_TRUE(contains(message, "shapes[0]")) << message;
	EXPECT_TRUE(contains(message, "band block")) << message;

	const std::string missing = readError(replaced(json, "\"frame_size\"", "\"frame_sise\""));

	EXPECT_TRUE(contains(missing, "shapes[0].frame_size: is missing")) << missing;

	const std::string negative = readError(replaced(json, "\"band_max_y\": 0", "\"band_max_y\": -7"));

	EXPECT_TRUE(contains(negative, "shapes[0].band_max_y: is -7, not an integer in [0, 255]")) << negative;

	// Stored splits (the ring's, shapes[1]) are checked; a second one is put before the first.
	const std::string split = readError(replaced(json, "\"splits_x\": [", "\"splits_x\": [0.25, 0,"));

	EXPECT_TRUE(contains(split, "shapes[1].splits_x[1]: is 0.000000, outside (0, 1)")) << split;

	EXPECT_TRUE(contains(readError(replaced(json, "\"fill_rule\": \"nonzero\"", "\"fill_rule\": \"winding\"")),
		"shapes[0].fill_rule: is 'winding', not one of nonzero, evenodd"));
	EXPECT_TRUE(contains(readError(replaced(json, "\"gradient_id\": 2", "\"gradient_id\": 9")), "composites[0].layers[0].gradient_id: is 9"));
	EXPECT_TRUE(contains(readError(replaced(json, "\"data\": \"", "\"data\": \"!")), "bufferViews[0].data: is not valid base64"));
	EXPECT_TRUE(contains(readError(json.substr(0, json.size() / 2)), "is not valid JSON"));
	EXPECT_TRUE(contains(readError(""), "'bad.file': is empty"));
	EXPECT_TRUE(contains(readError("PNG"), "starts with neither"));
}

TEST(Serial, NewerVersionsSaySo) {
	const std::string json = toJSON(test::featureAtlas());
	const std::string format = readError(replaced(json, "\"format_version\": 2", "\"format_version\": 4"));

	EXPECT_TRUE(contains(format, "asset.format_version: 4 is newer than this reader (3)")) << format;
	EXPECT_TRUE(contains(readError(replaced(json, "\"format_version\": 2", "\"format_version\": 1")),
		"asset.format_version: 1 is an earlier layout than this reader's oldest (2)"));
	EXPECT_TRUE(contains(readError(replaced(json, "\"version\": \"2.0\"", "\"version\": \"3.0\"")), "asset.version: is '3.0'"));

	std::string binary = toBinary(test::featureAtlas());

	putU32(binary, 4, 2);
	EXPECT_TRUE(contains(readError(binary), "container version: 2 is newer than this reader (1)"));
}

TEST(Serial, BinaryContainerErrorsSayWhatIsWrong) {
	const std::string binary = toBinary(test::featureAtlas());

	EXPECT_TRUE(contains(readError(binary.substr(0, binary.size() - 8)), "(truncated)"));
	EXPECT_TRUE(contains(readError(binary.substr(0, 10)), "too short"));

	std::string magic = binary;

	magic[1] = 'X';
	EXPECT_TRUE(contains(readError(magic), "magic: is 0x47555853, not \"SLUG\""));

	std::string jsonLength = binary;

	putU32(jsonLength, 12, 0xFFFFFFF0u);
	EXPECT_TRUE(contains(readError(jsonLength), "chunk 0 length: 4294967280 runs past the end of the file"));

	std::string binLength = binary;
	const uint32_t jsonChunk = uint32_t(uint8_t(binary[12])) | uint32_t(uint8_t(binary[13])) << 8 | uint32_t(uint8_t(binary[14])) << 16;

	putU32(binLength, 20 + jsonChunk, 12);
	EXPECT_TRUE(contains(readError(binLength), "chunk 1 length: 12 does not match"));
}

TEST(Serial, LyingBufferViewsAreRejectedBeforeUse) {
	std::string binary = toBinary(test::featureAtlas());
	const std::string key = "\"byteLength\":";
	// The longest byteLength in the compact JSON chunk becomes all nines: far past the BIN chunk,
	// without changing the JSON's length.
	std::size_t at = 0;
	std::size_t digits = 0;
	std::size_t view = 0;

	for(std::size_t i = 0, from = binary.find(key); from != std::string::npos; i++, from = binary.find(key, from + 1)) {
		const std::size_t start = from + key.size();
		const std::size_t n = binary.find_first_not_of("0123456789", start) - start;

		if(n > digits) std::tie(at, digits, view) = std::tuple(start, n, i);
	}

	binary.replace(at, digits, std::string(digits, '9'));

	const std::string message = readError(binary);

	EXPECT_TRUE(contains(message, "bufferViews[" + std::to_string(view) + "].byteLength")) << message;
	EXPECT_TRUE(contains(message, "run past the BIN chunk")) << message;
}

TEST(Serial, JsonBuffersReadWhateverTheirSpelling) {
	const Atlas atlas = test::featureAtlas();
	const std::string json = toJSON(atlas);

	// Base64 is moved out of the text before parsing: other spacing and an escaped key (left to
	// the parser) read the same, and moved data is still checked against its byteLength.
	test::expectSameAtlas(atlas, fromString(replaced(json, "\"data\": \"", "\"data\" \n:\t \"")));
	test::expectSameAtlas(atlas, fromString(replaced(json, "\"data\": \"", "\"d\\u0061ta\": \"")));
	EXPECT_TRUE(contains(readError(replaced(json, "\"data\": \"", "\"data\": \"1234")), "bufferViews[0].data: decodes to"));
}

// Format 3 holds gradient spreads and focal points; a file without them stays format 2, so that a
// format 2 reader still reads it, and one with them is refused by such a reader rather than drawn
// padded and concentric.
TEST(Serial, GradientSpreadsAndFocalPointsAreFormatThree) {
	EXPECT_TRUE(contains(toJSON(test::featureAtlas()), "\"format_version\": 2"));

	const Atlas atlas = test::gradientModesAtlas();

	for(const std::string& first : {toJSON(atlas), toBinary(atlas)}) {
		const Atlas read = fromString(first);

		EXPECT_TRUE(contains(first, "\"format_version\":3") || contains(first, "\"format_version\": 3"));
		test::expectSameAtlas(atlas, read);
		EXPECT_EQ(read.gradients().at(3).spread, GradientInfo::Spread::Reflect);
		EXPECT_EQ(read.gradients().at(4).focalX, 0.375f);
		EXPECT_EQ(read.gradients().at(4).focalY, -0.25f);
		EXPECT_EQ(read.gradients().at(4).spread, GradientInfo::Spread::Repeat);
		EXPECT_EQ(first.front() == '{' ? toJSON(read) : toBinary(read), first);
	}

	const std::string json = toJSON(atlas);

	EXPECT_TRUE(contains(json, "\"spread\": \"reflect\""));
	EXPECT_TRUE(contains(readError(replaced(json, "\"spread\": \"reflect\"", "\"spread\": \"sideways\"")),
		"gradients[3].spread: is 'sideways', not one of pad, reflect, repeat"));
	EXPECT_TRUE(contains(readError(replaced(json, "\"focal\": [", "\"focal\": [1, ")), "gradients[4].focal: has 3 entries, not 2 (x, y)"));

	std::string farther = json;
	const std::size_t focalX = farther.find("0.375", farther.find("\"focal\""));

	ASSERT_NE(focalX, std::string::npos);

	const std::string far = readError(farther.replace(focalX, 5, "1e9"));

	EXPECT_TRUE(contains(far, "gradients[4]: its focal point (1e+09, -0.25) is not finite or beyond 10000 radii")) << far;
}
