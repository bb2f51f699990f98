// The .slug form: one JSON document whose bufferViews carry their bytes in base64.

#include <ostream>

#include "base64.hpp"
#include "serial_document.hpp"
#include "slughorn/serial.hpp"

namespace slughorn::serial::detail {

namespace {

// More bufferViews than any layout uses: a bound on the work a lying file can ask for.
constexpr std::size_t MAX_VIEWS = 64;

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

	try {
		document.json = Json::parse(bytes.begin(), bytes.end());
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

		std::optional<std::vector<uint8_t>> data = base64Decode(view["data"].str());

		if(!data) view["data"].fail("is not valid base64");
		if(data->size() != size) view["data"].fail("decodes to " + std::to_string(data->size()) + " bytes, byteLength says " + std::to_string(size));

		document.decoded.push_back(std::move(*data));
		document.views.emplace_back(document.decoded.back());
	}

	return document;
}

} // namespace slughorn::serial::detail
