#pragma once

#include <concepts>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <string>
#include <string_view>

namespace slughorn {

// The stable name of a shape or composite: a codepoint (glyphs, emoji, your own numbering) or a
// string. Implicit from integers and strings, so every API taking a Key takes those too.
class Key {
public:
	enum class Type : uint8_t { Codepoint, Name };

	// Codepoint 0.
	Key() = default;

	// A codepoint; negative values or values above 32 bits throw std::invalid_argument.
	template<std::integral T>
		requires(!std::same_as<T, bool>)
	Key(T codepoint): _codepoint(checkedCodepoint(static_cast<long long>(codepoint), sizeof(T) > 4)) {}

	Key(const char* name);
	Key(std::string name);
	Key(std::string_view name);

	Type type() const noexcept { return _type; }
	bool isCodepoint() const noexcept { return type() == Type::Codepoint; }
	bool isName() const noexcept { return type() == Type::Name; }

	// The codepoint; throws std::logic_error for a named key.
	uint32_t codepoint() const;

	// The name; throws std::logic_error for a codepoint key.
	const std::string& name() const;

	// Human-readable form: "U+0041" for codepoints, the name itself for names.
	std::string str() const;

	std::size_t hash() const noexcept;

	// Codepoints order before names; each kind orders by value.
	friend bool operator==(const Key& a, const Key& b) noexcept {
		return a._type == b._type && a._codepoint == b._codepoint && a._name == b._name;
	}
	friend bool operator<(const Key& a, const Key& b) noexcept {
		if(a._type != b._type) return a._type == Type::Codepoint;

		return a._type == Type::Codepoint ? a._codepoint < b._codepoint : a._name < b._name;
	}
	friend bool operator!=(const Key& a, const Key& b) noexcept { return !(a == b); }
	friend bool operator>(const Key& a, const Key& b) noexcept { return b < a; }
	friend bool operator<=(const Key& a, const Key& b) noexcept { return !(b < a); }
	friend bool operator>=(const Key& a, const Key& b) noexcept { return !(a < b); }

private:
	static uint32_t checkedCodepoint(long long value, bool wide);

	// A tagged pair rather than std::variant: g++ 12 reports false maybe-uninitialized
	// warnings for a variant holding a string.
	Type _type = Type::Codepoint;
	uint32_t _codepoint = 0;
	std::string _name;
};

std::ostream& operator<<(std::ostream& os, const Key& key);

// Hands out consecutive keys: "prefix_0", "prefix_1", ... or, numbered, base, base+1, ...
// `force` tells backends that take names from their input (SVG ids) to use the iterator anyway.
class KeyIterator {
public:
	explicit KeyIterator(std::string prefix = "shape", bool force = false);
	explicit KeyIterator(uint32_t firstCodepoint, bool force = false);

	// The next key; advances the iterator.
	Key next();

	// The key next() would return, without advancing.
	Key peek() const;

	bool forced() const noexcept { return _force; }
	bool numbered() const noexcept { return _numbered; }
	const std::string& prefix() const noexcept { return _prefix; }

	// How many keys next() has returned.
	uint32_t count() const noexcept { return _count; }

private:
	std::string _prefix;
	uint32_t _base = 0;
	uint32_t _count = 0;
	bool _numbered = false;
	bool _force = false;
};

} // namespace slughorn

template<>
struct std::hash<slughorn::Key> {
	std::size_t operator()(const slughorn::Key& key) const noexcept { return key.hash(); }
};
