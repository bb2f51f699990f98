#include "PluginOptions.hpp"

#include <charconv>
#include <cmath>
#include <stdexcept>

#include <slughorn/key_text.hpp>
#include <slughorn/utf8.hpp>

namespace osgSlugPlugin {

namespace {

// Most grid columns accepted: more than any atlas has shapes in a row that can be looked at.
constexpr uint32_t MAX_GRID_COLUMNS = 65536;

[[noreturn]] void badValue(std::string_view name, std::string_view value, const std::string& why) {
	throw std::invalid_argument("option " + std::string(name) + "=" + std::string(value) + ": " + why);
}

uint32_t parseColumns(std::string_view value) {
	uint32_t columns = 0;
	const auto [end, error] = std::from_chars(value.data(), value.data() + value.size(), columns);

	if(error != std::errc() || end != value.data() + value.size() || columns == 0 || columns > MAX_GRID_COLUMNS)
		badValue("grid", value, "wants a whole number of columns, 1 to " + std::to_string(MAX_GRID_COLUMNS));

	return columns;
}

double parseSize(std::string_view value) {
	double size = 0;
	const auto [end, error] = std::from_chars(value.data(), value.data() + value.size(), size);

	if(error != std::errc() || end != value.data() + value.size() || !std::isfinite(size) || size <= 0)
		badValue("size", value, "wants a positive number of world units per em");

	return size;
}

} // namespace

std::vector<std::string> splitOptionWords(std::string_view options) {
	std::vector<std::string> words;
	std::string word;
	bool inWord = false;
	bool quoted = false;

	for(std::size_t i = 0; i < options.size(); i++) {
		const char c = options[i];
		const char next = i + 1 < options.size() ? options[i + 1] : '\0';

		if(c == '"') {
			quoted = !quoted;
			inWord = true;
		} else if(c == '\\' && (next == '"' || next == '\\')) {
			word += next;
			inWord = true;
			i++;
		} else if(c == '\\' && next == 'n') {
			word += '\n';
			inWord = true;
			i++;
		} else if(!quoted && (c == ' ' || c == '\t')) {
			if(inWord) words.push_back(std::move(word));

			word.clear();
			inWord = false;
		} else {
			word += c;
			inWord = true;
		}
	}

	if(quoted) throw std::invalid_argument("options '" + std::string(options) + "': a double quote is not closed");
	if(inWord) words.push_back(std::move(word));

	return words;
}

PluginOptions parseOptions(std::string_view options) {
	PluginOptions parsed;

	for(const std::string& word : splitOptionWords(options)) {
		const std::size_t equals = word.find('=');

		if(equals == std::string::npos) continue;

		const std::string_view name = std::string_view(word).substr(0, equals);
		const std::string_view value = std::string_view(word).substr(equals + 1);

		if(name == "composite") {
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
			if(value == "ssbo") parsed.path = DrawPath::SSBO;
			else if(value == "gl3") parsed.path = DrawPath::GL3;
			else badValue(name, value, "wants ssbo (GL 4.3) or gl3 (GL 3.3)");
		} else if(name == "grid") {
			parsed.gridColumns = parseColumns(value);
		} else if(name == "size") {
			parsed.size = parseSize(value);
		} else if(name == "format") {
			if(value == "slugb") parsed.streamFormat = StreamFormat::Binary;
			else if(value == "slug") parsed.streamFormat = StreamFormat::JSON;
			else badValue(name, value, "wants slug (JSON) or slugb (binary)");
		}
	}

	if(parsed.composite && parsed.text) throw std::invalid_argument("options composite= and text= exclude each other");

	return parsed;
}

} // namespace osgSlugPlugin
