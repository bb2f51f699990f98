#include "font_face.hpp"

#include <stdexcept>

namespace slughorn::cli {

FontFace::FontFace(const std::string& path) {
	if(FT_Init_FreeType(&_library) != 0) throw std::runtime_error("cannot initialize FreeType");

	if(const FT_Error error = FT_New_Face(_library, path.c_str(), 0, &_face); error != 0) {
		const char* text = FT_Error_String(error);

		FT_Done_FreeType(_library);

		throw std::runtime_error("cannot open font '" + path + "': " + (text ? text : "FreeType error " + std::to_string(error)));
	}
}

FontFace::~FontFace() {
	FT_Done_Face(_face);
	FT_Done_FreeType(_library);
}

} // namespace slughorn::cli
