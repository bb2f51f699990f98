#pragma once

#include <optional>
#include <string>

#include "slughorn/atlas.hpp"
#include "slughorn/freetype_load_config.hpp"
#include "slughorn/key.hpp"

namespace slughorn::cli {

// True for a path ending in .slug or .slugb (any case).
bool isAtlasPath(const std::string& path);

// The FreeType loaders' settings for the CLI: their warnings on stderr, the rest dropped.
freetype::LoadConfig warningConfig();

// What of a font's glyph openAtlas() loads.
enum class GlyphForm {
	Outline, // the glyph's outline, a shape under its codepoint key
	Color,   // its COLRv1/COLRv0 layers (first palette), a composite under its codepoint key, where
	         // the font has them; else its outline
};

// The atlas a subcommand works on: an atlas file read with serial::read, or, for any other path,
// a font from which the FreeType backend loads `glyph` (a codepoint key) into a built atlas.
// Throws std::runtime_error naming the path and what is missing.
Atlas openAtlas(const std::string& path, const std::optional<Key>& glyph = std::nullopt, GlyphForm form = GlyphForm::Outline);

} // namespace slughorn::cli
