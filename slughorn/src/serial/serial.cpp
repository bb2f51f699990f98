// Entry points of slughorn/serial.hpp: format choice by extension and by first byte, files and
// streams, and the dispatch between this library's layout and slughorn 1.x's.

#include "slughorn/serial.hpp"

#include <algorithm>
#include <cctype>
#include <cstring>
#include <fstream>
#include <iostream>
#include <memory>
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

Atlas read(std::span<const uint8_t> bytes, const std::string& source, const LogCallback& log) {
	if(bytes.empty()) throw ReadError(source, "", "is empty");

	const bool json = bytes[0] == '{';

	if(!json && bytes[0] != 'S') throw ReadError(source, "", "starts with neither '{' (.slug) nor 'S' (.slugb)");

	const detail::Document document = json ? detail::parseJsonForm(bytes, source) : detail::parseContainer(bytes, source);
	const detail::Field root(document.json, source);
	const detail::Field asset = root["asset"];
	const std::string& version = asset["version"].str();

	if(version == detail::UPSTREAM_ASSET_VERSION) return detail::importUpstream(document, source, log);
	if(version != detail::ASSET_VERSION)
		asset["version"].fail("is '" + version + "', not " + detail::ASSET_VERSION + " (this library) or " +
			detail::UPSTREAM_ASSET_VERSION + " (slughorn 1.x)");

	const uint32_t format = asset["format_version"].u32();

	if(format > FORMAT_VERSION)
		asset["format_version"].fail(std::to_string(format) + " is newer than this reader (" + std::to_string(FORMAT_VERSION) +
			"); the file was written by a newer slughorn");
	if(format < OLDEST_FORMAT_VERSION)
		asset["format_version"].fail(std::to_string(format) + " is an earlier layout than this reader's oldest (" +
			std::to_string(OLDEST_FORMAT_VERSION) + "), which it does not read; write the atlas again from its source");

	return detail::decodeAtlas(document, source);
}

Atlas read(std::istream& in, const std::string& source, const LogCallback& log) {
	// From the stream's buffer, as istreambuf_iterator reads (no stream state or exceptions), but
	// in one read of what is left when the buffer can tell its length (a file), else chunk by
	// chunk. The length only sizes the first chunk, up to MAX_FIRST_CHUNK_BYTES: a wrong one (a
	// directory reports 2^63 - 1 bytes) costs no more than that allocation.
	constexpr std::size_t CHUNK_BYTES = std::size_t(1) << 16;
	constexpr std::size_t MAX_FIRST_CHUNK_BYTES = std::size_t(1) << 28;
	const auto unknown = std::streambuf::pos_type(std::streambuf::off_type(-1));
	std::streambuf* buffer = in.rdbuf();

	if(!buffer) throw ReadError(source, "", "cannot be read (the stream has no buffer)");

	const std::streambuf::pos_type at = buffer->pubseekoff(0, std::ios::cur, std::ios::in);
	const std::streambuf::pos_type end = at == unknown ? unknown : buffer->pubseekoff(0, std::ios::end, std::ios::in);
	std::streamoff length = 0;

	if(end != unknown) {
		if(buffer->pubseekpos(at, std::ios::in) != at) throw ReadError(source, "", "cannot be read (it cannot seek back)");

		length = std::max<std::streamoff>(0, end - at);
	}

	std::size_t chunk = length > 0 ? std::min(static_cast<std::size_t>(length), MAX_FIRST_CHUNK_BYTES - 1) + 1 : CHUNK_BYTES;
	// Left uninitialized until read into: filling it first would cost as much as the read.
	std::unique_ptr<uint8_t[]> bytes;
	std::size_t size = 0;

	for(std::size_t capacity = 0;; chunk = capacity) {
		std::unique_ptr<uint8_t[]> grown = std::make_unique_for_overwrite<uint8_t[]>(capacity + chunk);

		if(size) std::memcpy(grown.get(), bytes.get(), size);

		bytes = std::move(grown);
		capacity += chunk;

		std::size_t got = 0;

		// A file buffer reports a failing read (a directory) by throwing.
		try {
			got = static_cast<std::size_t>(buffer->sgetn(reinterpret_cast<char*>(bytes.get() + size), static_cast<std::streamsize>(chunk)));
		} catch(const std::ios_base::failure& error) {
			throw ReadError(source, "", std::string("cannot be read: ") + error.what());
		}

		size += got;

		if(got < chunk) break;
	}

	if(in.bad() || (length > 0 && size == 0)) throw ReadError(source, "", "cannot be read");

	return read(std::span<const uint8_t>(bytes.get(), size), source, log);
}

// Through the stream path, so that files and streams are read alike.
Atlas read(const std::string& path, const LogCallback& log) {
	std::ifstream file(path, std::ios::binary);

	if(!file) throw ReadError(path, "", "cannot be opened");

	return read(file, path, log);
}

void warnToStderr(int level, const std::string& message) {
	if(level >= LOG_WARN) std::cerr << "warning: " << message << "\n";
}

} // namespace slughorn::serial
