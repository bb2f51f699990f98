// slughorn::text::layout over a shaper with one glyph per codepoint: bidi order against
// FriBiDi's own visual reordering, script itemization, wrapping at UAX #14 opportunities,
// mandatory breaks, alignment and errors.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include <fribidi.h>
#include <slughorn/text_layout.hpp>
#include <slughorn/utf8.hpp>

#include "codepoint_shaper.hpp"
#include "expect_error.hpp"

namespace {

using namespace slughorn::text;

using slughorn::test::CodepointShaper;

// The codepoints of a line in the order its glyphs are placed (left to right).
std::vector<uint32_t> visual(const Line& line) {
	std::vector<uint32_t> codepoints;

	for(const PlacedGlyph& g : line.glyphs) codepoints.push_back(g.glyphIndex);

	return codepoints;
}

// FriBiDi's own visual order of one paragraph: fribidi_log2vis's visual-to-logical map over the
// logical codepoints (its visual string has Arabic presentation forms and mirrored brackets,
// which are the shaper's business here).
std::vector<uint32_t> fribidiVisual(const std::string& utf8, FriBidiParType base) {
	std::vector<uint32_t> logical = slughorn::decodeUtf8(utf8);
	std::vector<uint32_t> shaped(logical.size());
	std::vector<FriBidiStrIndex> toLogical(logical.size());
	std::vector<uint32_t> out;

	EXPECT_NE(fribidi_log2vis(logical.data(), FriBidiStrIndex(logical.size()), &base, shaped.data(), nullptr, toLogical.data(), nullptr), 0);

	for(const FriBidiStrIndex i : toLogical) out.push_back(logical[std::size_t(i)]);

	return out;
}

TEST(TextLayout, MixedDirectionsComeOutInFriBiDisVisualOrder) {
	const CodepointShaper shaper;
	const struct Case {
		std::string text;
		Direction base;
		FriBidiParType fribidiBase;
	} cases[] = {
		{"abc \xD7\x90\xD7\x91\xD7\x92 123 def", Direction::LeftToRight, FRIBIDI_PAR_LTR},
		{"abc \xD7\x90\xD7\x91\xD7\x92 123 def", Direction::Auto, FRIBIDI_PAR_ON},
		{"\xD7\x90\xD7\x91\xD7\x92 abc, 45 \xD7\x93\xD7\x94!", Direction::Auto, FRIBIDI_PAR_ON},
		{"\xD8\xA7\xD9\x84\xD8\xB3\xD9\x84\xD8\xA7\xD9\x85 OpenSceneGraph 3.6 \xD8\xB9\xD9\x84\xD9\x8A\xD9\x83\xD9\x85.", Direction::Auto, FRIBIDI_PAR_ON},
		{"abc (\xD7\x90\xD7\x91 [cd] \xD7\x92) e", Direction::RightToLeft, FRIBIDI_PAR_RTL},
	};

	for(const Case& c : cases) {
		const Layout out = layout(c.text, shaper, {c.base});

		ASSERT_EQ(out.lines.size(), 1u) << c.text;
		EXPECT_EQ(visual(out.lines[0]), fribidiVisual(c.text, c.fribidiBase)) << c.text;
	}

	// The example of the issue, spelled out: digits after a Hebrew word join its right-to-left
	// run (rules W2, N1), so "123" comes before the reversed word.
	const std::vector<uint32_t> expected = {'a', 'b', 'c', ' ', '1', '2', '3', ' ', 0x05D2, 0x05D1, 0x05D0, ' ', 'd', 'e', 'f'};

	EXPECT_EQ(visual(layout("abc \xD7\x90\xD7\x91\xD7\x92 123 def", shaper).lines[0]), expected);
	EXPECT_EQ(layout("\xD7\x90\xD7\x91\xD7\x92 abc", shaper).direction, Direction::RightToLeft);
}

TEST(TextLayout, RunsAreItemizedByScriptAndDirection) {
	const CodepointShaper shaper;

	// Spaces and digits join the run they stand in; a combining mark stays with its letter.
	layout("ab\xD7\x90\xD7\x91 cd\xCC\x81 12", shaper);

	ASSERT_EQ(shaper.runs.size(), 3u);
	EXPECT_EQ(shaper.runs[0].text, "ab");
	EXPECT_EQ(shaper.runs[0].run.script, scriptTag('L', 'a', 't', 'n'));
	EXPECT_EQ(shaper.runs[0].run.direction, Direction::LeftToRight);
	EXPECT_EQ(shaper.runs[1].text, "\xD7\x90\xD7\x91");
	EXPECT_EQ(shaper.runs[1].run.script, scriptTag('H', 'e', 'b', 'r'));
	EXPECT_EQ(shaper.runs[1].run.direction, Direction::RightToLeft);
	EXPECT_EQ(shaper.runs[2].text, " cd\xCC\x81 12");
	EXPECT_EQ(shaper.runs[2].run.script, scriptTag('L', 'a', 't', 'n'));
}

TEST(TextLayout, WrapsAtBreakOpportunitiesWithinTheMaximumWidth) {
	const CodepointShaper shaper(1.0);
	const std::string text = "the quick brown fox jumps";
	LayoutOptions options;

	options.maximumWidth = 10.5;

	const Layout out = layout(text, shaper, options);
	std::vector<std::string> lines;

	for(const Line& line : out.lines) {
		lines.push_back(text.substr(line.begin, line.end - line.begin));
		EXPECT_LE(line.advance, options.maximumWidth);
		EXPECT_EQ(line.advance, double(line.end - line.begin));
	}

	// Greedy: "the quick " would be 10 wide with its space, which does not count at a line end.
	EXPECT_EQ(lines, (std::vector<std::string>{"the quick", "brown fox", "jumps"}));
	ASSERT_EQ(out.lines.size(), 3u);
	EXPECT_DOUBLE_EQ(out.lines[1].baseline, -1.2);
	EXPECT_DOUBLE_EQ(out.lines[2].baseline, -2.4);
	EXPECT_EQ(out.lines[1].glyphs.front().cluster, 10u);
	EXPECT_DOUBLE_EQ(out.lines[1].glyphs.front().x, 0.0);

	// No wrapping without a width: one line, its spaces kept.
	EXPECT_EQ(layout(text, shaper).lines.size(), 1u);
	EXPECT_DOUBLE_EQ(layout(text + "  ", shaper).lines[0].advance, double(text.size() + 2));

	// With one, the last line's end spaces go too (a found fuzz case: they made it too wide).
	const Layout spaced = layout(text + "  ", shaper, options);

	EXPECT_EQ(spaced.lines.back().end, text.size());
	EXPECT_DOUBLE_EQ(spaced.lines.back().advance, 5.0);
}

TEST(TextLayout, AWordWiderThanTheLineBreaksBetweenClusters) {
	const CodepointShaper shaper(1.0);
	LayoutOptions options;

	options.maximumWidth = 3;

	// "e" + combining acute is one cluster: never split from its mark.
	const std::string text = "abce\xCC\x81" "fgh ij";
	const Layout out = layout(text, shaper, options);
	std::vector<std::string> lines;

	for(const Line& line : out.lines) lines.push_back(text.substr(line.begin, line.end - line.begin));

	EXPECT_EQ(lines, (std::vector<std::string>{"abc", "e\xCC\x81" "fg", "h", "ij"}));
}

TEST(TextLayout, MandatoryBreaksAndNewlinesStartLines) {
	const CodepointShaper shaper;
	// U+2028 LINE SEPARATOR, then a CRLF.
	const std::string text = "one\xE2\x80\xA8two\r\nthree\n";
	const Layout out = layout(text, shaper);
	std::vector<std::string> lines;

	for(const Line& line : out.lines) lines.push_back(text.substr(line.begin, line.end - line.begin));

	EXPECT_EQ(lines, (std::vector<std::string>{"one", "two", "three", ""}));
}

// U+FFFF is libunibreak's end-of-string marker: a text holding one (CI's text layout fuzzer found
// "\0\0 U+FFFF o(") stopped its walk early, an assertion inside it. It breaks like U+FFFE now.
TEST(TextLayout, TheNoncharacterUFFFFBreaksLikeAnyUnassignedCodepoint) {
	const CodepointShaper shaper(1.0);
	LayoutOptions options;

	options.maximumWidth = 3;

	// Both noncharacters are 3 bytes in UTF-8: the lines must cut the two texts at the same offsets.
	const auto lines = [&](const std::string& noncharacter) {
		const std::string text = "ab" + noncharacter + " cd " + noncharacter + "o(";
		std::vector<std::pair<std::size_t, std::size_t>> cuts;

		for(const Line& line : layout(text, shaper, options).lines) cuts.emplace_back(line.begin, line.end);

		return cuts;
	};
	const auto ffff = lines("\xEF\xBF\xBF");

	EXPECT_EQ(ffff, lines("\xEF\xBF\xBE"));
	EXPECT_EQ(ffff.size(), 3u);

	// The fuzzer's input itself, with its NULs.
	EXPECT_EQ(layout(std::string("\0\0\xEF\xBF\xBFo(", 7), shaper).lines.size(), 1u);
}

TEST(TextLayout, AlignmentShiftsEachLine) {
	const CodepointShaper shaper(1.0);
	LayoutOptions options;

	options.align = slughorn::canvas::TextAlignX::Right;

	const Layout right = layout("abcd\nab", shaper, options);

	ASSERT_EQ(right.lines.size(), 2u);
	EXPECT_DOUBLE_EQ(right.lines[0].glyphs.front().x, -4.0);
	EXPECT_DOUBLE_EQ(right.lines[1].glyphs.front().x, -2.0);

	options.align = slughorn::canvas::TextAlignX::Center;
	EXPECT_DOUBLE_EQ(layout("abcd", shaper, options).lines[0].glyphs.front().x, -2.0);
}

// Vertical: each line a column of runs shaped vertical, in logical order (no bidi reordering),
// pens going down by the vertical advances from y = 0, columns a line height apart going right,
// wrapping at the maximum length and aligned along it.
TEST(TextLayout, VerticalColumnsGoDownAndWrapAtTheMaximumLength) {
	const CodepointShaper shaper(0.5);
	LayoutOptions options;

	options.vertical = true;
	options.lineHeight = 1.5;
	options.maximumWidth = 1.2;

	// "ab c" would be 1.5 long: "ab" | "cd", then the paragraph alef bet (Hebrew, kept in
	// logical order).
	const Layout columns = layout("ab cd\n\xD7\x90\xD7\x91", shaper, options);

	ASSERT_EQ(columns.lines.size(), 3u);

	for(std::size_t i = 0; i < columns.lines.size(); i++) {
		const Line& column = columns.lines[i];

		ASSERT_EQ(column.glyphs.size(), 2u) << i;
		EXPECT_DOUBLE_EQ(column.baseline, 1.5 * double(i));
		EXPECT_DOUBLE_EQ(column.advance, 1.0);
		EXPECT_DOUBLE_EQ(column.glyphs[0].x, 1.5 * double(i));
		EXPECT_DOUBLE_EQ(column.glyphs[0].y, 0.0);
		EXPECT_DOUBLE_EQ(column.glyphs[1].y, -0.5);
	}

	EXPECT_EQ(visual(columns.lines[2]), (std::vector<uint32_t>{0x5D0, 0x5D1}));

	for(const auto& shaped : shaper.runs) EXPECT_TRUE(shaped.run.vertical) << shaped.text;

	// Center: a column's middle at y = 0; Right: its end.
	options.align = slughorn::canvas::TextAlignX::Center;
	EXPECT_DOUBLE_EQ(layout("ab", shaper, options).lines[0].glyphs[0].y, 0.5);
	options.align = slughorn::canvas::TextAlignX::Right;
	EXPECT_DOUBLE_EQ(layout("ab", shaper, options).lines[0].glyphs[0].y, 1.0);
}

TEST(TextLayout, BadInputIsNamed) {
	const CodepointShaper shaper;

	slughorn::test::expectThrowsWith([&] { layout("ok\xC3", shaper); }, "malformed UTF-8 at byte 2");

	LayoutOptions options;

	options.lineHeight = std::nan("");
	slughorn::test::expectThrowsWith([&] { layout("x", shaper, options); }, "slughorn::text::layout: line height nan is not finite");
}

} // namespace
