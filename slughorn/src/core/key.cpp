#include "slughorn/key.hpp"

#include <cstdio>
#include <limits>
#include <ostream>
#include <stdexcept>

namespace slughorn {

Key::Key(const char* name): _type(Type::Name) {
	if(!name) throw std::invalid_argument("slughorn::Key: null name");

	_name = name;
}

Key::Key(std::string name): _type(Type::Name), _name(std::move(name)) {}

Key::Key(std::string_view name): _type(Type::Name), _name(name) {}

uint32_t Key::checkedCodepoint(long long value, bool wide) {
	// A 64-bit unsigned value above LLONG_MAX arrives negative here; both are out of range.
	if(value < 0 || (wide && value > static_cast<long long>(std::numeric_limits<uint32_t>::max())))
		throw std::invalid_argument("slughorn::Key: codepoint " + std::to_string(value) + " is outside 0..2^32-1");

	return static_cast<uint32_t>(value);
}

uint32_t Key::codepoint() const {
	if(isName()) throw std::logic_error("slughorn::Key: '" + _name + "' is a name, not a codepoint");

	return _codepoint;
}

const std::string& Key::name() const {
	if(isCodepoint()) throw std::logic_error("slughorn::Key: " + str() + " is a codepoint, not a name");

	return _name;
}

std::string Key::str() const {
	if(isName()) return _name;

	char buffer[16];

	std::snprintf(buffer, sizeof(buffer), "U+%04X", _codepoint);

	return buffer;
}

std::size_t Key::hash() const noexcept {
	// Names and codepoints hash apart: a name's hash is mixed with a constant.
	return isName() ? std::hash<std::string>{}(_name) ^ 0x9E3779B97F4A7C15ull : std::hash<uint32_t>{}(_codepoint);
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
