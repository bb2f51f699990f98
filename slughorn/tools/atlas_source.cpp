#include "atlas_source.hpp"

#include <algorithm>
#include <cctype>
#include <iostream>
#include <map>
#include <stdexcept>
#include <string_view>

#include "slughorn/freetype.hpp"
#include "slughorn/serial.hpp"

namespace slughorn::cli {

namespace {

bool endsWithNoCase(std::string_view text, std::string_view suffix) {
	return text.size() >= suffix.size() &&
		std::equal(suffix.begin(), suffix.end(), text.end() - static_cast<std::ptrdiff_t>(suffix.size()),
			[](char a, char b) { return std::tolower(static_cast<unsigned char>(a)) == std::tolower(static_cast<unsigned char>(b)); });
}

} // namespace

freetype::LoadConfig warningConfig() {
	freetype::LoadConfig config;

	config.log = [](int level, const std::string& message) {
		if(level >= freetype::LOG_WARN) std::cerr << "warning: " << message << "\n";
	};

	return config;
}

bool isAtlasPath(const std::string& path) {
	return endsWithNoCase(path, ".slug") || endsWithNoCase(path, ".slugb");
}

Atlas openAtlas(const std::string& path, const std::optional<Key>& glyph, GlyphForm form) {
	if(isAtlasPath(path)) return serial::read(path);

	if(!glyph) throw std::runtime_error("'" + path + "' is not an atlas file (.slug or .slugb)");
	if(!glyph->isCodepoint()) throw std::runtime_error("a font has glyphs for codepoints only, not for the name '" + glyph->name() + "'");

	Atlas atlas;
	const freetype::LoadConfig config = warningConfig();
	std::map<uint32_t, CompositeShape> colored;

	if(form == GlyphForm::Outline || freetype::loadEmojiFont(path, {glyph->codepoint()}, atlas, colored, config) == 0)
		freetype::loadFontGlyphs(path, {glyph->codepoint()}, atlas, config);

	if(!atlas.getShape(*glyph) && !atlas.getComposite(*glyph)) throw std::runtime_error("font '" + path + "' has no glyph for " + glyph->str());

	atlas.build();

	return atlas;
}

} // namespace slughorn::cli
