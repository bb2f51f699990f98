#include "font_command.hpp"

#include <iostream>
#include <optional>
#include <stdexcept>

#include "arguments.hpp"
#include "atlas_source.hpp"
#include "font_face.hpp"
#include "key_argument.hpp"
#include "progress.hpp"
#include "slughorn/freetype.hpp"
#include "slughorn/harfbuzz.hpp"
#include "slughorn/key_text.hpp"
#include "slughorn/utf8.hpp"
#include "slughorn/serial.hpp"
#include "usage_error.hpp"

namespace slughorn::cli {

namespace {

constexpr uint32_t FIRST_PRINTABLE = 0x20;
constexpr uint32_t LAST_PRINTABLE = 0x7E;

struct FontOptions {
	std::string font;
	std::string output;
	std::vector<uint32_t> codepoints; // empty with `all`
	std::vector<std::string> texts;   // UTF-8, checked
	std::optional<std::string> append; // the atlas file that the glyphs are added to
	std::optional<uint32_t> maxRows;
	bool all = false;
	std::optional<bool> progress; // --progress / --quiet
};

std::vector<uint32_t> printableAscii() {
	std::vector<uint32_t> codepoints;

	for(uint32_t cp = FIRST_PRINTABLE; cp <= LAST_PRINTABLE; cp++) codepoints.push_back(cp);

	return codepoints;
}

uint32_t rangeEnd(const std::string& text) {
	const Key key = parseKeyArgument(text);

	if(!key.isCodepoint() || text.size() < 3 || (text[0] != 'U' && text[0] != 'u'))
		throw UsageError("--range wants U+XXXX-U+YYYY, not '" + text + "'");

	return key.codepoint();
}

FontOptions parseOptions(const std::vector<std::string>& args) {
	FontOptions options;
	std::vector<std::string> positional;
	int selections = 0;

	for(std::size_t i = 0; i < args.size(); i++) {
		const std::string& arg = args[i];

		if(arg == "--ascii") {
			options.codepoints = printableAscii();
			selections++;
		} else if(const auto range = optionValue(args, i, "--range")) {
			const std::size_t dash = range->find('-');

			if(dash == std::string::npos) throw UsageError("--range wants U+XXXX-U+YYYY, not '" + *range + "'");

			const uint32_t first = rangeEnd(range->substr(0, dash));
			const uint32_t last = rangeEnd(range->substr(dash + 1));

			if(first > last) throw UsageError("--range '" + *range + "' ends before it starts");

			for(uint32_t cp = first; cp <= last; cp++) options.codepoints.push_back(cp);
			selections++;
		} else if(const auto chars = optionValue(args, i, "--chars")) {
			try {
				options.codepoints = decodeUtf8(*chars);
			} catch(const std::invalid_argument& error) {
				throw UsageError(std::string("--chars: ") + error.what());
			}
			selections++;
		} else if(const auto text = optionValue(args, i, "--text")) {
			try {
				(void)decodeUtf8(*text);
			} catch(const std::invalid_argument& error) {
				throw UsageError(std::string("--text: ") + error.what());
			}
			options.texts.push_back(*text);
		} else if(const auto append = optionValue(args, i, "--append")) {
			if(options.append) throw UsageError("give --append once");
			options.append = *append;
		} else if(const auto rows = optionValue(args, i, "--max-rows")) {
			options.maxRows = parseInteger(*rows, "--max-rows", 1, Atlas::MAX_TEXTURE_HEIGHT);
		} else if(arg == "--all") {
			options.all = true;
			selections++;
		} else if(progressOption(arg, options.progress)) {
		} else if(isOption(arg)) rejectOption(arg);
		else positional.push_back(arg);
	}

	// Appending writes the file back unless an output is given.
	if(options.append) expectPositional(positional, 1, 2, "<font> --append <atlas> [out.slug|out.slugb]");
	else expectPositional(positional, 2, 2, "<font> <out.slug|out.slugb>");

	if(selections > 1) throw UsageError("give one of --ascii, --range, --chars, --all");
	if(selections == 0 && options.texts.empty()) options.codepoints = printableAscii();

	options.font = positional[0];
	options.output = positional.size() > 1 ? positional[1] : *options.append;

	if(!isAtlasPath(options.output)) throw UsageError("the output '" + options.output + "' must end in .slug or .slugb");

	return options;
}

// The glyphs that laying each text out takes (ligatures, contextual forms, bidi), under the keys
// osgSlug::Font gives them.
std::vector<freetype::IndexedGlyph> textGlyphs(FT_Face face, const std::vector<std::string>& texts) {
	const harfbuzz::Shaper shaper(face);
	const freetype::GlyphKeys keys(face);
	std::vector<freetype::IndexedGlyph> glyphs;

	for(const std::string& utf8 : texts) {
		for(const text::Line& line : text::layout(utf8, shaper).lines) {
			for(const text::PlacedGlyph& glyph : line.glyphs) glyphs.push_back({glyph.glyphIndex, keys.glyphKey(glyph.glyphIndex)});
		}
	}

	return glyphs;
}

} // namespace

int runFont(const std::vector<std::string>& args) {
	FontOptions options = parseOptions(args);
	const FontFace face(options.font);

	if(options.all) {
		FT_UInt glyphIndex = 0;

		for(FT_ULong cp = FT_Get_First_Char(face.get(), &glyphIndex); glyphIndex != 0; cp = FT_Get_Next_Char(face.get(), cp, &glyphIndex))
			options.codepoints.push_back(static_cast<uint32_t>(cp));
	}

	Progress progress(options.progress);
	// An appended file's shapes keep their texels; build() packs the new glyphs after them.
	Atlas atlas = options.append ? serial::read(*options.append) : Atlas();
	const std::size_t before = atlas.shapes().size();
	freetype::LoadConfig config;
	std::size_t done = 0;
	std::size_t step = std::max<std::size_t>(1, options.codepoints.size() / 100);

	config.log = [](int level, const std::string& message) {
		if(level >= freetype::LOG_WARN) std::cerr << "\nwarning: " << message << "\n";
	};

	for(uint32_t cp : options.codepoints) {
		freetype::loadGlyph(face.get(), cp, atlas, config);

		if(++done % step == 0 || done == options.codepoints.size()) progress.count(done, options.codepoints.size(), "glyphs");
	}

	if(!options.texts.empty()) progress.stage("loading the glyphs of the text");

	freetype::loadGlyphIndices(face.get(), textGlyphs(face.get(), options.texts), atlas, config);

	const std::string& target = options.append ? *options.append : options.output;

	try {
		if(options.maxRows) atlas.setMaxTextureHeight(*options.maxRows);

		progress.stage("building the atlas of " + std::to_string(atlas.shapes().size()) + " glyphs");
		atlas.build();
	} catch(const std::exception& error) {
		throw std::runtime_error("cannot add the glyphs to '" + target + "': " + error.what());
	}

	progress.stage("writing " + options.output);
	serial::write(atlas, options.output);

	std::cout << options.output << ": " << atlas.shapes().size() << " glyphs";
	if(options.append) std::cout << " (" << atlas.shapes().size() - before << " added)";
	std::cout << ", " << atlas.getPackingStats().curves << " curves\n";

	return 0;
}

} // namespace slughorn::cli
