#pragma once

// Atlas files: .slug (JSON, buffers in base64) and .slugb (a glTF-like binary container), both
// holding a built atlas: textures, shapes (with their em-space curves), composites, gradients and
// packing stats. Layout and version rules: slughorn/FORMAT.md ("Atlas files").
//
// The implementation is compiled into the slughorn library; SLUGHORN_SERIAL_IMPLEMENTATION (the
// single-header convention of other backends) is accepted and changes nothing.

#include <cstdint>
#include <iosfwd>
#include <span>
#include <stdexcept>
#include <string>

#include "atlas.hpp"
#include "log.hpp"

namespace slughorn::serial {

// Version of the JSON layout: the newest this library reads and writes. A file is written with
// the lowest version that holds it, so that what readers of an older version can draw stays
// readable by them: 3 where a gradient has a spread or a focal point (a version 2 reader would
// draw them padded and concentric), else 2.
inline constexpr uint32_t FORMAT_VERSION = 3;
// The oldest version this library reads (format 1 was never released).
inline constexpr uint32_t OLDEST_FORMAT_VERSION = 2;
// Version of the .slugb container (header and chunks), shared with slughorn 1.x.
inline constexpr uint32_t CONTAINER_VERSION = 1;

// A file that cannot be read: what() is "slughorn::serial: '<source>': <field>: <problem>",
// e.g. "slughorn::serial: 'font.slugb': shapes[3].band_tex_x: is 600: the band block is outside the band texture
// (width 512)". `field` is empty for problems of the file as a whole.
class ReadError : public std::runtime_error {
public:
	ReadError(std::string source, std::string field, const std::string& problem);

	const std::string& source() const noexcept { return _source; }
	const std::string& field() const noexcept { return _field; }

private:
	std::string _source;
	std::string _field;
};

// Writes a built atlas, choosing the format by extension (.slug = JSON, .slugb = binary).
// Throws std::logic_error for an unbuilt atlas, std::invalid_argument for another extension or
// a non-finite value, std::runtime_error naming the path when the file cannot be written.
void write(const Atlas& atlas, const std::string& path);

// The JSON form (.slug) to a stream; same exceptions as write().
void writeJSON(const Atlas& atlas, std::ostream& out);

// The binary form (.slugb) to a stream; same exceptions as write().
void writeBinary(const Atlas& atlas, std::ostream& out);

// Writes warnings (level LOG_WARN and up) to std::cerr, one line each: read()'s default log.
void warnToStderr(int level, const std::string& message);

// Reads an atlas file of this library or of slughorn 1.x (whose shapes are rebuilt from its
// textures in this library's layout). The format comes from the first byte ('{' JSON, 'S'
// binary). The result is built (is_built()) and needs no backend. Throws ReadError for anything
// missing, malformed, inconsistent or too new; never reads outside the input. What a 1.x file
// holds that has no equivalent here (FORMAT.md, "slughorn 1.x import") is left out, each part
// with a LOG_WARN message to `log` in ReadError's form, naming its field; {} discards them.
Atlas read(const std::string& path, const LogCallback& log = warnToStderr);

// The same from a stream; `source` names it in errors.
Atlas read(std::istream& in, const std::string& source = "<stream>", const LogCallback& log = warnToStderr);

// The same from bytes in memory.
Atlas read(std::span<const uint8_t> bytes, const std::string& source = "<memory>", const LogCallback& log = warnToStderr);

} // namespace slughorn::serial
