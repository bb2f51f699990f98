// The single-translation-unit pattern of the user guide (section 6.1): the FreeType backend's
// implementation, color glyphs included, compiled here rather than taken from the library.
// Exit status 0 when a plain glyph and a color glyph load.

#define SLUGHORN_FREETYPE_IMPLEMENTATION
#include <slughorn/freetype.hpp>

#include <cstdio>
#include <map>

int main() {
	slughorn::Atlas atlas;
	std::map<uint32_t, slughorn::CompositeShape> glyphs;

	const std::size_t plain = slughorn::freetype::loadFontGlyphs(SLUGHORN_DATA_DIR "/SlughornTestCFF.otf", {'S'}, atlas);
	const std::size_t color = slughorn::freetype::loadEmojiFont(SLUGHORN_DATA_DIR "/SlughornTestCOLRv1.ttf", {0xE101}, atlas, glyphs);

	std::printf("plain %zu, color %zu (%zu layers)\n", plain, color, glyphs.count(0xE101) ? glyphs.at(0xE101).size() : 0);

	return plain == 1 && color == 1 && glyphs.at(0xE101).size() == 1 ? 0 : 1;
}
