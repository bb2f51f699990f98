// The .slug form: one JSON document whose bufferViews carry their bytes in base64.

#include <algorithm>
#include <charconv>
#include <ostream>
#include <string_view>

#include "serial/base64.hpp"
#include "serial/document.hpp"
#include "slughorn/serial.hpp"

namespace slughorn::serial::detail {

namespace {

bool isBase64Character(char c) {
	return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '+' || c == '/' || c == '=';
}

// The index just past the closing quote of the JSON string opening at `open`, or npos.
std::size_t stringEnd(std::string_view text, std::size_t open) {
	for(std::size_t i = open + 1; i < text.size(); i++) {
		if(text[i] == '\\') i++;
		else if(text[i] == '"') return i + 1;
	}

	return std::string_view::npos;
}

// The text with the contents of every "data" string made only of base64 characters moved out
// (the JSON lexer would take megabytes of them one character at a time): each becomes its
// position in `cut`, written in digits (base64Of maps it back). Digits are base64 characters, so
// an all-digit "data" string of the file is moved too. Anything malformed is left to the parser.
struct CutText {
	std::string json;
	std::vector<std::string_view> cut;
};

CutText cutBase64(std::string_view text) {
	static constexpr std::string_view KEY = "\"data\"";
	CutText out;
	std::size_t copied = 0;

	out.json.reserve(text.size());

	for(std::size_t at = text.find('"'); at != std::string_view::npos; at = text.find('"', at)) {
		const std::size_t end = stringEnd(text, at);

		if(end == std::string_view::npos) break;

		const bool dataKey = text.substr(at, end - at) == KEY;
		std::size_t value = text.find_first_not_of(" \t\r\n", end);

		at = end;

		if(!dataKey || value == std::string_view::npos || text[value] != ':') continue;

		value = text.find_first_not_of(" \t\r\n", value + 1);

		if(value == std::string_view::npos || text[value] != '"') continue;

		const std::size_t valueEnd = stringEnd(text, value);

		if(valueEnd == std::string_view::npos) break;

		const std::string_view content = text.substr(value + 1, valueEnd - value - 2);

		at = valueEnd;

		if(!std::all_of(content.begin(), content.end(), isBase64Character)) continue;

		out.json.append(text, copied, value + 1 - copied);
		out.json += std::to_string(out.cut.size());
		out.cut.push_back(content);
		copied = valueEnd - 1;
	}

	out.json.append(text, copied, std::string_view::npos);

	return out;
}

// The base64 text of a "data" member: a position in `cut`, or (a string cutBase64 left, such as
// one with escapes) the member itself.
std::string_view base64Of(const std::string& stored, const std::vector<std::string_view>& cut) {
	std::size_t index = 0;
	const auto [end, error] = std::from_chars(stored.data(), stored.data() + stored.size(), index);
	const bool position = !stored.empty() && error == std::errc() && end == stored.data() + stored.size() && index < cut.size();

	return position ? cut[index] : std::string_view(stored);
}

} // namespace

void writeJsonForm(Encoded encoded, std::ostream& out) {
	// The base64 goes straight into the text: the JSON serializer would copy and escape-check
	// megabytes of it one character at a time. Each view gets an empty "data" placeholder; they
	// are the first "data" members after "bufferViews", which only "asset" and "band_texture"
	// (no user strings) precede in the sorted dump.
	std::size_t base64Bytes = 0;

	for(std::size_t i = 0; i < encoded.views.size(); i++) {
		Json& view = encoded.json["bufferViews"][i];

		view["byteOffset"] = 0;
		view["data"] = "";
		base64Bytes += (encoded.views.at(i).size() + 2) / 3 * 4;
	}

	const std::string json = encoded.json.dump(1, '\t');
	const std::string placeholder = "\"data\": \"";
	std::string text;
	std::size_t from = 0;
	std::size_t at = json.find("\"bufferViews\"");

	text.reserve(json.size() + base64Bytes + 1);

	for(const std::span<const uint8_t> view : encoded.views) {
		at = json.find(placeholder + "\"", at) + placeholder.size();
		text.append(json, from, at - from);
		base64Append(view, text);
		from = at;
	}

	text.append(json, from, std::string::npos);
	text += '\n';
	out.write(text.data(), static_cast<std::streamsize>(text.size()));
}

Document parseJsonForm(std::span<const uint8_t> bytes, const std::string& source) {
	Document document;
	const CutText text = cutBase64(std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));

	try {
		document.json = Json::parse(text.json);
	} catch(const Json::exception& error) {
		throw ReadError(source, "", std::string("is not valid JSON: ") + error.what());
	}

	const Field root(document.json, source);
	const Field views = root["bufferViews"];
	const std::size_t count = views.size(MAX_VIEWS);

	document.decoded.reserve(count);

	for(std::size_t i = 0; i < count; i++) {
		const Field view = views.at(i);
		const uint32_t size = view["byteLength"].u32();

		if(view.has("byteOffset") && view["byteOffset"].u32() != 0) view["byteOffset"].fail("must be 0 in a .slug file");

		const std::optional<std::vector<uint8_t>> data = base64Decode(base64Of(view["data"].str(), text.cut));

		if(!data) view["data"].fail("is not valid base64");
		if(data->size() != size) view["data"].fail("decodes to " + std::to_string(data->size()) + " bytes, byteLength says " + std::to_string(size));

		document.decoded.push_back(std::move(*data));
		document.views.emplace_back(document.decoded.back());
	}

	return document;
}

} // namespace slughorn::serial::detail
