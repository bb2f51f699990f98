#pragma once

#include <string>

#include <ft2build.h>
#include FT_FREETYPE_H

namespace slughorn::cli {

// A font file opened with FreeType (face 0, on a library of its own), closed with this object.
class FontFace {
public:
	// Throws std::runtime_error naming the path and FreeType's error.
	explicit FontFace(const std::string& path);
	~FontFace();

	FontFace(const FontFace&) = delete;
	FontFace& operator=(const FontFace&) = delete;

	FT_Face get() const noexcept { return _face; }

private:
	FT_Library _library = nullptr;
	FT_Face _face = nullptr;
};

} // namespace slughorn::cli
