#include "font_command.hpp"

#include <unistd.h>

#include <iostream>
#include <memory>
#include <stdexcept>

#include "arguments.hpp"
#include "atlas_source.hpp"
#include "key_argument.hpp"
#include "slughorn/freetype.hpp"
#include "slughorn/key_text.hpp"
#include "slughorn/utf8.hpp"
#include "slughorn/serial.hpp"
#include "usage_error.hpp"

namespace slughorn::cli {

namespace {

constexpr uint32_t FIRST_PRINTABLE = 0x20;
constexpr uint32_t LAST_PRINTABLE = 0x7E;
constexpr int PROGRESS_WIDTH = 40;

struct FontOptions {
	std::string font;
	std::string output;
	std::vector<uint32_t> codepoints; // empty with `all`
	bool all = false;
	bool progress = false;
};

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
			for(uint32_t cp = FIRST_PRINTABLE; cp <= LAST_PRINTABLE; cp++) options.codepoints.push_back(cp);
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
		} else if(arg == "--all") {
			options.all = true;
			selections++;
		} else if(arg == "--progress") options.progress = true;
		else if(isOption(arg)) throw UsageError("unknown option '" + arg + "'");
		else positional.push_back(arg);
	}

	expectPositional(positional, 2, 2, "<font> <out.slug|out.slugb>");

	if(selections > 1) throw UsageError("give one of --ascii, --range, --chars, --all");
	if(selections == 0)
		for(uint32_t cp = FIRST_PRINTABLE; cp <= LAST_PRINTABLE; cp++) options.codepoints.push_back(cp);
	if(!isAtlasPath(positional[1])) throw UsageError("the output '" + positional[1] + "' must end in .slug or .slugb");

	options.font = positional[0];
	options.output = positional[1];

	return options;
}

struct LibraryRelease {
	void operator()(FT_Library library) const { FT_Done_FreeType(library); }
};

struct FaceRelease {
	void operator()(FT_Face face) const { FT_Done_Face(face); }
};

// A one-line bar redrawn in place with '\r'.
void drawProgress(std::size_t done, std::size_t total) {
	const int filled = total ? static_cast<int>(PROGRESS_WIDTH * done / total) : PROGRESS_WIDTH;

	std::cerr << "\r[" << std::string(std::size_t(filled), '#') << std::string(std::size_t(PROGRESS_WIDTH - filled), ' ') << "] "
			  << done << "/" << total << " glyphs" << std::flush;
}

} // namespace

int runFont(const std::vector<std::string>& args) {
	FontOptions options = parseOptions(args);
	FT_Library rawLibrary = nullptr;

	if(FT_Init_FreeType(&rawLibrary) != 0) throw std::runtime_error("cannot initialize FreeType");

	const std::unique_ptr<FT_LibraryRec_, LibraryRelease> library(rawLibrary);
	FT_Face rawFace = nullptr;

	if(const FT_Error error = FT_New_Face(library.get(), options.font.c_str(), 0, &rawFace); error != 0) {
		const char* text = FT_Error_String(error);

		throw std::runtime_error("cannot open font '" + options.font + "': " + (text ? text : "FreeType error " + std::to_string(error)));
	}

	const std::unique_ptr<FT_FaceRec_, FaceRelease> face(rawFace);

	if(options.all) {
		FT_UInt glyphIndex = 0;

		for(FT_ULong cp = FT_Get_First_Char(face.get(), &glyphIndex); glyphIndex != 0; cp = FT_Get_Next_Char(face.get(), cp, &glyphIndex))
			options.codepoints.push_back(static_cast<uint32_t>(cp));
	}

	const bool progress = options.progress || isatty(STDERR_FILENO);
	Atlas atlas;
	freetype::LoadConfig config;
	std::size_t done = 0;
	std::size_t step = std::max<std::size_t>(1, options.codepoints.size() / 100);

	config.log = [](int level, const std::string& message) {
		if(level >= freetype::LOG_WARN) std::cerr << "\nwarning: " << message << "\n";
	};

	for(uint32_t cp : options.codepoints) {
		freetype::loadGlyph(face.get(), cp, atlas, config);

		if(progress && (++done % step == 0 || done == options.codepoints.size())) drawProgress(done, options.codepoints.size());
	}

	if(progress) std::cerr << "\n";

	atlas.build();
	serial::write(atlas, options.output);

	std::cout << options.output << ": " << atlas.shapes().size() << " glyphs, " << atlas.getPackingStats().curves << " curves\n";

	return 0;
}

} // namespace slughorn::cli
