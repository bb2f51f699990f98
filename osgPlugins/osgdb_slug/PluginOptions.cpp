#include "PluginOptions.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <stdexcept>

#include <slughorn/key_text.hpp>
#include <slughorn/utf8.hpp>

#include "OptionWords.hpp"

namespace osgSlugPlugin {

namespace {

// Most grid columns accepted: more than any atlas has shapes in a row that can be looked at.
constexpr uint32_t MAX_GRID_COLUMNS = 65536;

// Most pixels per em of readImage: a glyph then fills a 4096-pixel square.
constexpr double MAX_PIXELS_PER_EM = 4096;

// osgSlug::setDebugMode's modes.
constexpr int MAX_DEBUG_MODE = 6;

const char* const COLOR_FORMS = "wants #rrggbb, #rrggbbaa (hex) or r,g,b or r,g,b,a (each 0 to 1)";

[[noreturn]] void badValue(std::string_view name, std::string_view value, const std::string& why) {
	throw std::invalid_argument("option " + std::string(name) + "=" + std::string(value) + ": " + why);
}

// `text` as a number when all of it is one, else nothing.
template<typename Number>
std::optional<Number> numberOf(std::string_view text) {
	Number number{};
	const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), number);

	if(error != std::errc() || end != text.data() + text.size()) return std::nullopt;

	return number;
}

uint32_t parseColumns(std::string_view value) {
	const std::optional<uint32_t> columns = numberOf<uint32_t>(value);

	if(!columns || *columns == 0 || *columns > MAX_GRID_COLUMNS)
		badValue("grid", value, "wants a whole number of columns, 1 to " + std::to_string(MAX_GRID_COLUMNS));

	return *columns;
}

double parsePixelsPerEm(std::string_view value) {
	const std::optional<double> ppem = numberOf<double>(value);

	if(!ppem || !std::isfinite(*ppem) || *ppem <= 0 || *ppem > MAX_PIXELS_PER_EM)
		badValue("ppem", value, "wants pixels per em, more than 0 and at most " + std::to_string(int(MAX_PIXELS_PER_EM)));

	return *ppem;
}

double parseSize(std::string_view value) {
	const std::optional<double> size = numberOf<double>(value);

	if(!size || !std::isfinite(*size) || *size <= 0) badValue("size", value, "wants a positive number of world units per em");

	return *size;
}

// #rrggbb[aa] as 0..1 channels, or nothing.
std::optional<slughorn::Color> hexColor(std::string_view hex) {
	if(hex.size() != 6 && hex.size() != 8) return std::nullopt;

	float channels[4] = {1, 1, 1, 1};

	for(std::size_t i = 0; i < hex.size() / 2; i++) {
		uint32_t byte = 0;
		const char* first = hex.data() + 2 * i;
		const auto [end, error] = std::from_chars(first, first + 2, byte, 16);

		if(error != std::errc() || end != first + 2) return std::nullopt;

		channels[i] = float(byte) / 255.0f;
	}

	return slughorn::Color{channels[0], channels[1], channels[2], channels[3]};
}

// r,g,b[,a] with each channel in 0..1 (osgviewer's --clear-color form), or nothing.
std::optional<slughorn::Color> listColor(std::string_view list) {
	float channels[4] = {1, 1, 1, 1};
	std::size_t count = 0;

	for(std::size_t start = 0; start <= list.size(); count++) {
		const std::size_t comma = std::min(list.find(',', start), list.size());
		const std::optional<float> channel = numberOf<float>(list.substr(start, comma - start));

		if(count == 4 || !channel || !(*channel >= 0.0f && *channel <= 1.0f)) return std::nullopt;

		channels[count] = *channel;
		start = comma + 1;
	}

	if(count < 3) return std::nullopt;

	return slughorn::Color{channels[0], channels[1], channels[2], channels[3]};
}

slughorn::Color parseColor(std::string_view name, std::string_view value) {
	const std::optional<slughorn::Color> color = value.starts_with('#') ? hexColor(value.substr(1)) : listColor(value);

	if(!color) badValue(name, value, COLOR_FORMS);

	return *color;
}

bool parseSwitch(std::string_view name, std::string_view value) {
	if(value == "on") return true;
	if(value == "off") return false;

	badValue(name, value, "wants on or off");
}

int parseDebugMode(std::string_view value) {
	const std::optional<int> mode = numberOf<int>(value);

	if(!mode || *mode < 0 || *mode > MAX_DEBUG_MODE)
		badValue("debug", value,
			"wants a debug mode 0 to 6 (0 none, 1 checkerboard bands, 2 band edges, 3 quad borders, 4 heatmap, 5 heatmap and band edges, 6 quads)");

	return *mode;
}

DrawPath parsePath(std::string_view value) {
	if(value == "auto") return DrawPath::Auto;
	if(value == "ssbo") return DrawPath::SSBO;
	if(value == "gl3") return DrawPath::GL3;

	badValue("path", value, "wants auto (SSBO where a context has GL 4.3, else GL3), ssbo or gl3 (GL 3.3)");
}

} // namespace

PluginOptions parseOptions(std::string_view options) {
	PluginOptions parsed;

	for(const std::string& word : splitOptionWords(options)) {
		const std::size_t equals = word.find('=');
		const std::string_view name = std::string_view(word).substr(0, equals);
		const std::string_view value = equals == std::string::npos ? std::string_view() : std::string_view(word).substr(equals + 1);

		if(equals == std::string::npos) {
			parsed.unknownWords.push_back(word);
		} else if(name == "composite") {
			try {
				parsed.composite = slughorn::parseKeyText(value);
			} catch(const std::invalid_argument& e) {
				badValue(name, value, e.what());
			}
		} else if(name == "text") {
			if(value.empty()) badValue(name, value, "the text is empty");

			try {
				parsed.text = slughorn::decodeUtf8(value);
			} catch(const std::invalid_argument& e) {
				badValue(name, value, e.what());
			}
		} else if(name == "path") {
			parsed.path = parsePath(value);
		} else if(name == "grid") {
			parsed.gridColumns = parseColumns(value);
		} else if(name == "size") {
			parsed.size = parseSize(value);
		} else if(name == "ppem") {
			parsed.pixelsPerEm = parsePixelsPerEm(value);
		} else if(name == "color") {
			parsed.color = parseColor(name, value);
		} else if(name == "background") {
			parsed.background = parseColor(name, value);
		} else if(name == "textmode") {
			parsed.textMode = parseSwitch(name, value);
		} else if(name == "quality") {
			if(value == "exact") parsed.exact = true;
			else if(value == "rays") parsed.exact = false;
			else badValue(name, value, "wants rays (two rays per pixel, the default) or exact (the area inside each pixel)");
		} else if(name == "debug") {
			parsed.debugMode = parseDebugMode(value);
		} else if(name == "upright") {
			parsed.upright = parseSwitch(name, value);
		} else if(name == "format") {
			if(value == "slugb") parsed.streamFormat = StreamFormat::Binary;
			else if(value == "slug") parsed.streamFormat = StreamFormat::JSON;
			else badValue(name, value, "wants slug (JSON) or slugb (binary)");
		} else {
			parsed.unknownWords.push_back(word);
		}
	}

	if(parsed.composite && parsed.text) throw std::invalid_argument("options composite= and text= exclude each other");

	return parsed;
}

} // namespace osgSlugPlugin
