#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include <slughorn/key_text.hpp>
#include <slughorn/utf8.hpp>

using slughorn::Key;
using slughorn::parseKeyText;

TEST(KeyText, SingleCharactersAreTheirCodepoints) {
	EXPECT_EQ(parseKeyText("g"), Key('g'));
	// One digit is that digit, not codepoint 5.
	EXPECT_EQ(parseKeyText("5"), Key('5'));
	EXPECT_EQ(parseKeyText("\xC3\xA9"), Key(0xE9u));           // é
	EXPECT_EQ(parseKeyText("\xE2\x98\x83"), Key(0x2603u));     // snowman
	EXPECT_EQ(parseKeyText("\xF0\x9F\x98\x80"), Key(0x1F600u)); // emoji, four bytes
}

TEST(KeyText, HexFormsAreCodepointsAndTheRestAreNames) {
	EXPECT_EQ(parseKeyText("U+0041"), Key(0x41u));
	EXPECT_EQ(parseKeyText("u+1f600"), Key(0x1F600u));
	EXPECT_EQ(parseKeyText("U+10FFFF"), Key(0x10FFFFu));
	EXPECT_EQ(parseKeyText("65"), Key("65"));
	EXPECT_EQ(parseKeyText("ring"), Key("ring"));
	EXPECT_EQ(parseKeyText("U+"), Key("U+"));
	EXPECT_EQ(parseKeyText("U+00G1"), Key("U+00G1"));
	EXPECT_EQ(parseKeyText("caf\xC3\xA9"), Key("caf\xC3\xA9"));
}

TEST(KeyText, RejectsMalformedInputQuotingIt) {
	for(const char* bad : {"", "U+12345678", "U+110000", "U+D800", "\xC3", "\xC0\xAF", "\xED\xA0\x80", "\xF4\x90\x80\x80", "ab\xFF"})
		EXPECT_THROW(parseKeyText(bad), std::invalid_argument) << "'" << bad << "'";

	try {
		parseKeyText("U+110000");
	} catch(const std::invalid_argument& error) {
		EXPECT_NE(std::string(error.what()).find("'U+110000'"), std::string::npos) << error.what();
	}
}

TEST(KeyText, DecodesUtf8Text) {
	EXPECT_EQ(slughorn::decodeUtf8("A\xC3\xA9\xE2\x98\x83"), (std::vector<uint32_t>{0x41, 0xE9, 0x2603}));
	EXPECT_TRUE(slughorn::decodeUtf8("").empty());
	EXPECT_THROW(slughorn::decodeUtf8("ok\xE2\x98"), std::invalid_argument);
}

// Each byte that starts no well-formed sequence becomes one U+FFFD; good sequences stay as they are.
TEST(KeyText, RepairsMalformedUtf8ByteByByte) {
	const slughorn::Utf8Repair clean = slughorn::repairUtf8("A\xC3\xA9");

	EXPECT_EQ(clean.text, "A\xC3\xA9");
	EXPECT_TRUE(clean.replacedAt.empty());

	// A truncated 3-byte sequence (2 bytes), an overlong NUL, a lone continuation byte, a surrogate.
	const slughorn::Utf8Repair bad = slughorn::repairUtf8("ok\xE2\x98!\xC0\x80x\x80\xED\xA0\x80");
	const std::string fffd = "\xEF\xBF\xBD";

	EXPECT_EQ(bad.text, "ok" + fffd + fffd + "!" + fffd + fffd + "x" + fffd + fffd + fffd + fffd);
	EXPECT_EQ(bad.replacedAt, (std::vector<std::size_t>{2, 3, 5, 6, 8, 9, 10, 11}));
	EXPECT_NO_THROW(slughorn::decodeUtf8(bad.text));
}

// UTF-32 to UTF-8 at every length boundary, round trip through the decoder; values that are no
// scalar value (surrogates, past U+10FFFF) become U+FFFD, their indices named.
TEST(KeyText, EncodesCodepointsReplacingNonScalarValues) {
	const std::vector<uint32_t> scalars = {0x0, 0x7F, 0x80, 0x7FF, 0x800, 0xD7FF, 0xE000, 0xFFFF, 0x10000, 0x10FFFF};
	const slughorn::Utf8Repair good = slughorn::encodeUtf8(scalars);

	EXPECT_TRUE(good.replacedAt.empty());
	EXPECT_EQ(slughorn::decodeUtf8(good.text), scalars);
	EXPECT_EQ(slughorn::encodeUtf8({0x41, 0xE9, 0x2603, 0x1F600}).text, "A\xC3\xA9\xE2\x98\x83\xF0\x9F\x98\x80");

	const slughorn::Utf8Repair bad = slughorn::encodeUtf8({'a', 0xD800, 'b', 0xDFFF, 0x110000, 0xFFFFFFFF});
	const std::string fffd = "\xEF\xBF\xBD";

	EXPECT_EQ(bad.text, "a" + fffd + "b" + fffd + fffd + fffd);
	EXPECT_EQ(bad.replacedAt, (std::vector<std::size_t>{1, 3, 4, 5}));
}
