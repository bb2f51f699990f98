#pragma once

#include <optional>
#include <string>

#include "slughorn/atlas.hpp"
#include "slughorn/key.hpp"

namespace slughorn::cli {

// True for a path ending in .slug or .slugb (any case).
bool isAtlasPath(const std::string& path);

// The atlas a subcommand works on: an atlas file read with serial::read, or, for any other path,
// a font from which the FreeType backend loads `glyph` (a codepoint key) into a built atlas.
// Throws std::runtime_error naming the path and what is missing.
Atlas openAtlas(const std::string& path, const std::optional<Key>& glyph = std::nullopt);

} // namespace slughorn::cli
