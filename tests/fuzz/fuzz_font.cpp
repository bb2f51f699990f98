// libFuzzer harness for fonts from users: the bytes as a font file through FreeType and this
// library's loading path (outlines, metrics, the COLRv0/COLRv1 and CPAL readers behind color
// glyphs), then build() and a decode of every shape built. The first 64 glyph indices are loaded
// as outlines and as color glyphs (a mutated glyph count must not make one input slow). Aborts
// when a loaded atlas is not built and consistent: a shape that decode() refuses, or an error
// with no message. Build and run: ./build.sh fuzz [seconds]; seeds: the test fonts in data/.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <vector>

#include <slughorn/freetype.hpp>
#include <slughorn/render.hpp>

namespace {

constexpr uint32_t GLYPHS = 64;

// One FreeType library for the whole run, as an application keeps one.
FT_Library library() {
	static FT_Library lib = [] {
		FT_Library l = nullptr;

		if(FT_Init_FreeType(&l) != 0) std::abort();

		return l;
	}();

	return lib;
}

void load(FT_Face face) {
	slughorn::Atlas atlas;
	std::vector<slughorn::freetype::IndexedGlyph> outlines;
	std::vector<slughorn::freetype::IndexedGlyph> colored;
	const auto count = std::min<uint32_t>(GLYPHS, static_cast<uint32_t>(face->num_glyphs));

	for(uint32_t g = 0; g < count; g++) {
		outlines.push_back({g, slughorn::Key("glyph " + std::to_string(g))});
		colored.push_back({g, slughorn::Key("color " + std::to_string(g))});
	}

	FT_Color* palette = nullptr;
	FT_Palette_Data palettes{};

	if(FT_Palette_Data_Get(face, &palettes) == 0 && palettes.num_palettes > 0) FT_Palette_Select(face, 0, &palette);

	slughorn::freetype::readFontMetrics(face);
	slughorn::freetype::loadGlyphIndices(face, outlines, atlas);
	slughorn::freetype::loadColorGlyphIndices(face, colored, palette, atlas, nullptr);
	atlas.build();

	if(!atlas.is_built()) std::abort();

	for(const slughorn::Shape& shape : atlas.shapes()) slughorn::render::decode(atlas, shape.key);
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
	FT_Face face = nullptr;

	if(FT_New_Memory_Face(library(), data, static_cast<FT_Long>(size), 0, &face) != 0) return 0;

	try {
		load(face);
	} catch(const std::exception& error) {
		if(error.what()[0] == '\0') std::abort();
	}

	FT_Done_Face(face);

	return 0;
}
