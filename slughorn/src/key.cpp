#include "slughorn/key.hpp"

#include <cstdio>
#include <limits>
#include <ostream>
#include <stdexcept>

namespace slughorn {

Key::Key(const char* name): _value(std::string(name ? name : "")) {
	if(!name) throw std::invalid_argument("slughorn::Key: null name");
}

Key::Key(std::string name): _value(std::move(name)) {}

Key::Key(std::string_view name): _value(std::string(name)) {}

uint32_t Key::checkedCodepoint(long long value, bool wide) {
	// A 64-bit unsigned value above LLONG_MAX arrives negative here; both are out of range.
	if(value < 0 || (wide && value > static_cast<long long>(std::numeric_limits<uint32_t>::max())))
		throw std::invalid_argument("slughorn::Key: codepoint " + std::to_string(value) + " is outside 0..2^32-1");

	return static_cast<uint32_t>(value);
}

uint32_t Key::codepoint() const {
	if(const auto* cp = std::get_if<uint32_t>(&_value)) return *cp;

	throw std::logic_error("slughorn::Key: '" + std::get<std::string>(_value) + "' is a name, not a codepoint");
}

const std::string& Key::name() const {
	if(const auto* name = std::get_if<std::string>(&_value)) return *name;

	throw std::logic_error("slughorn::Key: " + str() + " is a codepoint, not a name");
}

std::string Key::str() const {
	if(const auto* name = std::get_if<std::string>(&_value)) return *name;

	char buffer[16];

	std::snprintf(buffer, sizeof(buffer), "U+%04X", std::get<uint32_t>(_value));

	return buffer;
}

std::size_t Key::hash() const noexcept {
	return std::hash<std::variant<uint32_t, std::string>>{}(_value);
}

std::ostream& operator<<(std::ostream& os, const Key& key) {
	return os << key.str();
}

KeyIterator::KeyIterator(std::string prefix, bool force): _prefix(std::move(prefix)), _force(force) {}

KeyIterator::KeyIterator(uint32_t firstCodepoint, bool force): _base(firstCodepoint), _numbered(true), _force(force) {}

Key KeyIterator::peek() const {
	if(_numbered) {
		if(_count > std::numeric_limits<uint32_t>::max() - _base)
			throw std::overflow_error("slughorn::KeyIterator: numbered keys ran past 2^32-1");

		return Key(_base + _count);
	}

	return Key(_prefix + "_" + std::to_string(_count));
}

Key KeyIterator::next() {
	Key key = peek();

	_count++;

	return key;
}

} // namespace slughorn
