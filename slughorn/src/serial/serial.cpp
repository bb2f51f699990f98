// Entry points of slughorn/serial.hpp: format choice by extension and by first byte, files and
// streams, and the dispatch between this library's layout and slughorn 1.x's.

#include "slughorn/serial.hpp"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <iterator>
#include <sstream>

#include "serial/document.hpp"
#include "serial/names.hpp"

namespace slughorn::serial {

namespace {

bool endsWith(const std::string& text, const std::string& suffix) {
	if(text.size() < suffix.size()) return false;

	return std::equal(suffix.begin(), suffix.end(), text.end() - static_cast<std::ptrdiff_t>(suffix.size()),
		[](char expected, char actual) { return std::tolower(static_cast<unsigned char>(actual)) == expected; });
}

std::string message(const std::string& source, const std::string& field, const std::string& problem) {
	return "slughorn::serial: '" + source + "': " + (field.empty() ? "" : field + ": ") + problem;
}

// Serialization of values that JSON cannot hold (invalid UTF-8 in a key name) surfaces here.
template<typename Write>
void writeChecked(const Atlas& atlas, detail::ShapeForm shapes, std::ostream& out, Write write) {
	try {
		write(detail::encodeAtlas(atlas, shapes), out);
	} catch(const detail::Json::exception& error) {
		throw std::invalid_argument(std::string("slughorn::serial::write: ") + error.what());
	}

	if(!out) throw std::runtime_error("slughorn::serial::write: the stream failed");
}

} // namespace

ReadError::ReadError(std::string source, std::string field, const std::string& problem)
	: std::runtime_error(message(source, field, problem)), _source(std::move(source)), _field(std::move(field)) {}

void writeJSON(const Atlas& atlas, std::ostream& out) {
	writeChecked(atlas, detail::ShapeForm::Json, out, detail::writeJsonForm);
}

void writeBinary(const Atlas& atlas, std::ostream& out) {
	writeChecked(atlas, detail::ShapeForm::Table, out, detail::writeContainer);
}

void write(const Atlas& atlas, const std::string& path) {
	const bool binary = endsWith(path, ".slugb");

	if(!binary && !endsWith(path, ".slug"))
		throw std::invalid_argument("slughorn::serial::write: '" + path + "' has neither the .slug nor the .slugb extension");

	// Encoded first, so that a failure leaves no half-written file.
	std::ostringstream buffer;

	if(binary) writeBinary(atlas, buffer);
	else writeJSON(atlas, buffer);

	std::ofstream file(path, std::ios::binary | std::ios::trunc);
	const std::string bytes = std::move(buffer).str();

	file.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
	file.close();

	if(!file) throw std::runtime_error("slughorn::serial::write: cannot write '" + path + "'");
}

Atlas read(std::span<const uint8_t> bytes, const std::string& source) {
	if(bytes.empty()) throw ReadError(source, "", "is empty");

	const bool json = bytes[0] == '{';

	if(!json && bytes[0] != 'S') throw ReadError(source, "", "starts with neither '{' (.slug) nor 'S' (.slugb)");

	const detail::Document document = json ? detail::parseJsonForm(bytes, source) : detail::parseContainer(bytes, source);
	const detail::Field root(document.json, source);
	const detail::Field asset = root["asset"];
	const std::string& version = asset["version"].str();

	if(version == detail::UPSTREAM_ASSET_VERSION) return detail::importUpstream(document, source);
	if(version != detail::ASSET_VERSION)
		asset["version"].fail("is '" + version + "', not " + detail::ASSET_VERSION + " (this library) or " +
			detail::UPSTREAM_ASSET_VERSION + " (slughorn 1.x)");

	const uint32_t format = asset["format_version"].u32();

	if(format > FORMAT_VERSION)
		asset["format_version"].fail(std::to_string(format) + " is newer than this reader (" + std::to_string(FORMAT_VERSION) +
			"); the file was written by a newer slughorn");
	// Format 1 was never released: no reader of it is kept.
	if(format < FORMAT_VERSION)
		asset["format_version"].fail(std::to_string(format) + " is an earlier layout than this reader's (" + std::to_string(FORMAT_VERSION) +
			"), which it does not read; write the atlas again from its source");

	return detail::decodeAtlas(document, source);
}

Atlas read(std::istream& in, const std::string& source) {
	const std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());

	if(in.bad()) throw ReadError(source, "", "cannot be read");

	return read(std::span<const uint8_t>(bytes), source);
}

Atlas read(const std::string& path) {
	std::ifstream file(path, std::ios::binary | std::ios::ate);

	if(!file) throw ReadError(path, "", "cannot be opened");

	const std::streamoff size = file.tellg();

	if(size < 0) throw ReadError(path, "", "cannot be read");

	std::vector<uint8_t> bytes(static_cast<std::size_t>(size));

	file.seekg(0);
	file.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));

	if(!file) throw ReadError(path, "", "cannot be read");

	return read(std::span<const uint8_t>(bytes), path);
}

} // namespace slughorn::serial
