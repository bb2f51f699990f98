#pragma once

// The parts of an atlas file shared by its two forms (.slug JSON, .slugb container) and by the
// readers of the two layouts (this library's, slughorn 1.x's). slughorn/FORMAT.md describes them.

#include <cstddef>
#include <cstdint>
#include <iosfwd>
#include <span>
#include <string>
#include <vector>

#include "serial/field.hpp"
#include "slughorn/atlas.hpp"

namespace slughorn::serial::detail {

// More bufferViews than any layout uses: a bound on the work a lying file can ask for (both forms).
inline constexpr std::size_t MAX_VIEWS = 64;

// A parsed file: the JSON and the bytes of each bufferView (checked against its byteLength).
struct Document {
	Json json;
	std::vector<std::span<const uint8_t>> views;
	// Decoded base64 of a .slug file (views point into it); empty for .slugb (views point into
	// the caller's bytes).
	std::vector<std::vector<uint8_t>> decoded;
};

// Where a document keeps its shapes: a binary table (.slugb) or JSON objects (.slug, readable).
enum class ShapeForm { Table, Json };

// A document to write: JSON whose bufferViews lack byteOffset/data, and their bytes.
struct Encoded {
	Json json;
	std::vector<std::span<const uint8_t>> views;
	// Buffers built for the file (curve runs, shape table), which views point into.
	std::vector<std::vector<uint8_t>> buffers;
};

// The document of a built atlas (throws as serial::write does).
Encoded encodeAtlas(const Atlas& atlas, ShapeForm shapes);

// The .slug form: bufferViews with byteOffset 0 and base64 data.
void writeJsonForm(Encoded encoded, std::ostream& out);
// Parses a .slug file.
Document parseJsonForm(std::span<const uint8_t> bytes, const std::string& source);

// The .slugb form: header, JSON chunk, BIN chunk.
void writeContainer(Encoded encoded, std::ostream& out);
// Parses a .slugb file; the views point into `bytes`.
Document parseContainer(std::span<const uint8_t> bytes, const std::string& source);

// An atlas from a document of this library's layout (format_version checked by the caller).
Atlas decodeAtlas(const Document& document, const std::string& source);

// An atlas from a slughorn 1.x document: curves recovered from its textures, rebuilt here; what
// has no equivalent here is left out with a warning to `log`.
Atlas importUpstream(const Document& document, const std::string& source, const LogCallback& log);

// The bufferView a JSON field refers to, checked to exist.
uint32_t viewIndex(const Document& document, const Field& indexField);

// The bytes of bufferView `index` (a JSON field holding it), checked to be a texture of
// `format` with `texelBytes` per texel, `width` texels wide (0 = any width up to the atlas limit)
// and a plausible height; sets width and height.
struct TextureView {
	std::span<const uint8_t> bytes;
	uint32_t width = 0;
	uint32_t height = 0;
};
TextureView textureView(const Document& document, const Field& indexField, const char* format, uint32_t texelBytes,
	uint32_t width);

} // namespace slughorn::serial::detail
