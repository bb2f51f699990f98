// The .slugb container: the glTF .glb chunk layout with magic "SLUG" (FORMAT.md, "Atlas files").

#include <cstdio>
#include <cstring>
#include <ostream>

#include "serial/document.hpp"
#include "slughorn/serial.hpp"

namespace slughorn::serial::detail {

namespace {

constexpr uint32_t MAGIC = 0x47554C53;      // "SLUG" read as a little-endian u32
constexpr uint32_t CHUNK_JSON = 0x4E4F534A; // "JSON"
constexpr uint32_t CHUNK_BIN = 0x004E4942;  // "BIN\0"
constexpr std::size_t HEADER_BYTES = 12;
constexpr std::size_t CHUNK_HEADER_BYTES = 8;
constexpr std::size_t ALIGNMENT = 4;

uint32_t readU32(std::span<const uint8_t> bytes, std::size_t at) {
	return uint32_t(bytes[at]) | uint32_t(bytes[at + 1]) << 8 | uint32_t(bytes[at + 2]) << 16 | uint32_t(bytes[at + 3]) << 24;
}

void putU32(std::string& out, uint32_t v) {
	for(int shift = 0; shift < 32; shift += 8) out += static_cast<char>((v >> shift) & 0xFF);
}

std::size_t padded(std::size_t n) {
	return (n + ALIGNMENT - 1) / ALIGNMENT * ALIGNMENT;
}

std::string hex(uint32_t v) {
	char text[11];

	std::snprintf(text, sizeof(text), "0x%08X", v);

	return text;
}

} // namespace

void writeContainer(Encoded encoded, std::ostream& out) {
	std::size_t binBytes = 0;

	for(std::size_t i = 0; i < encoded.views.size(); i++) {
		encoded.json["bufferViews"][i]["byteOffset"] = binBytes;
		binBytes = padded(binBytes + encoded.views.at(i).size());
	}

	std::string json = encoded.json.dump();

	json.resize(padded(json.size()), ' ');

	const std::size_t total = HEADER_BYTES + CHUNK_HEADER_BYTES + json.size() + (binBytes ? CHUNK_HEADER_BYTES + binBytes : 0);

	if(total > UINT32_MAX) throw std::length_error("slughorn::serial::writeBinary: the atlas needs more than 4 GiB");

	std::string head;

	putU32(head, MAGIC);
	putU32(head, CONTAINER_VERSION);
	putU32(head, static_cast<uint32_t>(total));
	putU32(head, static_cast<uint32_t>(json.size()));
	putU32(head, CHUNK_JSON);
	out.write(head.data(), static_cast<std::streamsize>(head.size()));
	out.write(json.data(), static_cast<std::streamsize>(json.size()));

	if(binBytes) {
		static constexpr char ZEROS[ALIGNMENT] = {};
		std::string binHead;

		putU32(binHead, static_cast<uint32_t>(binBytes));
		putU32(binHead, CHUNK_BIN);
		out.write(binHead.data(), static_cast<std::streamsize>(binHead.size()));

		for(const auto& view : encoded.views) {
			out.write(reinterpret_cast<const char*>(view.data()), static_cast<std::streamsize>(view.size()));
			out.write(ZEROS, static_cast<std::streamsize>(padded(view.size()) - view.size()));
		}
	}
}

Document parseContainer(std::span<const uint8_t> bytes, const std::string& source) {
	const auto fail = [&](const std::string& field, const std::string& problem) { throw ReadError(source, field, problem); };

	if(bytes.size() < HEADER_BYTES + CHUNK_HEADER_BYTES)
		fail("", "is " + std::to_string(bytes.size()) + " bytes, too short for a .slugb header (" +
			std::to_string(HEADER_BYTES + CHUNK_HEADER_BYTES) + ")");
	if(readU32(bytes, 0) != MAGIC) fail("magic", "is " + hex(readU32(bytes, 0)) + ", not \"SLUG\"");

	const uint32_t version = readU32(bytes, 4);

	if(version > CONTAINER_VERSION)
		fail("container version", std::to_string(version) + " is newer than this reader (" + std::to_string(CONTAINER_VERSION) +
			"); the file was written by a newer slughorn");
	if(version == 0) fail("container version", "is 0");

	const uint32_t length = readU32(bytes, 8);

	if(length != bytes.size())
		fail("length", "the header says " + std::to_string(length) + " bytes, the file has " + std::to_string(bytes.size()) +
			(length > bytes.size() ? " (truncated)" : ""));

	const uint32_t jsonLength = readU32(bytes, HEADER_BYTES);
	const uint32_t jsonType = readU32(bytes, HEADER_BYTES + 4);
	const std::size_t jsonStart = HEADER_BYTES + CHUNK_HEADER_BYTES;

	if(jsonType != CHUNK_JSON) fail("chunk 0 type", "is " + hex(jsonType) + ", not JSON (0x4E4F534A)");
	if(jsonLength > bytes.size() - jsonStart)
		fail("chunk 0 length", std::to_string(jsonLength) + " runs past the end of the file (" +
			std::to_string(bytes.size() - jsonStart) + " bytes left)");

	Document document;
	const std::size_t binHeader = jsonStart + jsonLength;
	std::span<const uint8_t> bin;

	try {
		document.json = Json::parse(bytes.begin() + static_cast<std::ptrdiff_t>(jsonStart), bytes.begin() + static_cast<std::ptrdiff_t>(binHeader));
	} catch(const Json::exception& error) {
		fail("chunk 0", std::string("is not valid JSON: ") + error.what());
	}

	if(binHeader < bytes.size()) {
		if(bytes.size() - binHeader < CHUNK_HEADER_BYTES) fail("chunk 1", "is cut off in its header");

		const uint32_t binLength = readU32(bytes, binHeader);
		const uint32_t binType = readU32(bytes, binHeader + 4);

		if(binType != CHUNK_BIN) fail("chunk 1 type", "is " + hex(binType) + ", not BIN (0x004E4942)");
		if(binLength != bytes.size() - binHeader - CHUNK_HEADER_BYTES)
			fail("chunk 1 length", std::to_string(binLength) + " does not match the " +
				std::to_string(bytes.size() - binHeader - CHUNK_HEADER_BYTES) + " bytes after its header");

		bin = bytes.subspan(binHeader + CHUNK_HEADER_BYTES, binLength);
	}

	const Field root(document.json, source);
	const Field views = root["bufferViews"];
	const std::size_t count = views.size(MAX_VIEWS);

	for(std::size_t i = 0; i < count; i++) {
		const Field view = views.at(i);
		const uint32_t offset = view["byteOffset"].u32();
		const uint32_t size = view["byteLength"].u32();

		if(uint64_t(offset) + size > bin.size())
			view["byteLength"].fail("bytes " + std::to_string(offset) + " + " + std::to_string(size) + " run past the BIN chunk (" +
				std::to_string(bin.size()) + " bytes)");

		document.views.push_back(bin.subspan(offset, size));
	}

	return document;
}

} // namespace slughorn::serial::detail
