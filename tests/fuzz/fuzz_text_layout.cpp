// libFuzzer harness for slughorn::text::layout (UTF-8 from users: labels, chat, localized
// strings): bidi, script runs, line breaking and wrapping over a shaper with one glyph per
// codepoint. The first two bytes choose the options (vertical columns among them), the rest is the text. Aborts when the
// layout loses a letter or draws a character twice, places one outside its line, overlaps
// lines, or lets a line that could wrap exceed the width. Build and run: ./build.sh fuzz [seconds].

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <set>
#include <stdexcept>
#include <string_view>

#include <slughorn/text_layout.hpp>
#include <slughorn/utf8.hpp>

#include "../slughorn/codepoint_shaper.hpp"

namespace {

using namespace slughorn::text;
using slughorn::test::CodepointShaper;

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
	if(size < 2) return 0;

	LayoutOptions options;

	options.direction = Direction(data[0] % 3);
	options.align = slughorn::canvas::TextAlignX(data[0] / 3 % 3);
	options.vertical = data[0] / 9 % 2 != 0;
	options.maximumWidth = data[1] / 16.0;

	const std::string_view text(reinterpret_cast<const char*>(data + 2), size - 2);
	Layout layout;

	try {
		layout = slughorn::text::layout(text, CodepointShaper(), options);
	} catch(const std::invalid_argument& error) {
		if(error.what()[0] == '\0') std::abort();

		return 0;
	}

	std::set<uint32_t> clusters;
	std::size_t previousEnd = 0;

	for(const Line& line : layout.lines) {
		if(line.begin < previousEnd || line.end < line.begin || line.end > text.size()) std::abort();

		previousEnd = line.end;

		std::size_t wide = 0;

		for(const PlacedGlyph& g : line.glyphs) {
			if(g.cluster < line.begin || g.cluster >= line.end || !clusters.insert(g.cluster).second) std::abort();

			wide += !CodepointShaper::isMark(g.glyphIndex);
		}

		// Only a line of one spacing character may be wider than the width.
		if(options.maximumWidth > 0 && line.advance > options.maximumWidth + 1e-9 && wide > 1) std::abort();
	}

	// Only line ends (separators, and the spaces before them or at a wrap) may be left out:
	// every letter and digit is drawn.
	std::size_t at = 0;

	for(const uint32_t c : slughorn::decodeUtf8(text)) {
		const bool letter = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || (c >= 0x05D0 && c <= 0x05EA) ||
			(c >= 0x0620 && c <= 0x064A);

		if(letter && !clusters.count(uint32_t(at))) std::abort();

		at += slughorn::utf8Length(c);
	}

	return 0;
}
