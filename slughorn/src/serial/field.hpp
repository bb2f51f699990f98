#pragma once

// Checked access to the JSON of an untrusted atlas file: every read names the file, the field
// path ("shapes[3].band_tex_x") and the offending value when it is missing or wrong.

#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>

#include <nlohmann/json.hpp>

#include "slughorn/key.hpp"
#include "slughorn/scalar.hpp"

namespace slughorn::serial::detail {

using Json = nlohmann::json;

// A position in a parsed document. Children keep a pointer to their parent (the path is only
// spelled out on error), so a child must not outlive the Field it came from: name every Field
// that a named Field is taken from (`const Field views = root["bufferViews"]; views.at(i)`).
class Field {
public:
	Field(const Json& root, const std::string& source): _value(&root), _source(&source) {}

	// A required member of an object.
	Field operator[](const char* key) const;
	// An element of an array (checked against size()).
	Field at(std::size_t index) const;
	// Whether an object has the member (a non-object has none).
	bool has(const char* key) const;

	// The element count of an array; more than `max` is an error.
	std::size_t size(std::size_t max = std::numeric_limits<std::size_t>::max()) const;

	// An unsigned integer in [0, max].
	uint32_t u32(uint32_t max = std::numeric_limits<uint32_t>::max()) const;
	// A number that is finite once rounded to slug_t.
	slug_t f32() const;
	bool boolean() const;
	const std::string& str() const;
	// {"type": "codepoint", "value": N} or {"type": "name", "value": "..."}.
	Key key() const;

	const Json& json() const noexcept { return *_value; }
	const std::string& source() const noexcept { return *_source; }
	// "shapes[3].band_tex_x"; empty at the root.
	std::string path() const;

	// Throws ReadError for this field.
	[[noreturn]] void fail(const std::string& problem) const;

private:
	Field(const Json& value, const Field& parent, const char* key, std::size_t index)
		: _value(&value), _source(parent._source), _parent(&parent), _key(key), _index(index) {}

	const Json* _value;
	const std::string* _source;
	const Field* _parent = nullptr;
	const char* _key = nullptr;
	std::size_t _index = 0;
};

// A short rendering of a JSON value for error messages.
std::string describe(const Json& value);

} // namespace slughorn::serial::detail
