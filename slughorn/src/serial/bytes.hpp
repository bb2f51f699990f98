#pragma once

// Little-endian fields of the binary buffers of atlas files (the shape table, the curve runs):
// appending them, and reading them from untrusted bytes with every read checked.

#include <bit>
#include <cstdint>
#include <cstring>
#include <span>
#include <string>
#include <type_traits>
#include <vector>

#include "serial/field.hpp"

namespace slughorn::serial::detail {

static_assert(std::endian::native == std::endian::little, "atlas files store little-endian values as they are in memory");

template<typename T>
	requires std::is_arithmetic_v<T>
void append(std::vector<uint8_t>& out, T value) {
	const std::size_t at = out.size();

	out.resize(at + sizeof(T));
	std::memcpy(out.data() + at, &value, sizeof(T));
}

// A cursor over the bytes of one bufferView; running out fails with the view's field path.
class ByteReader {
public:
	ByteReader(std::span<const uint8_t> bytes, const Field& view): _bytes(bytes), _view(&view) {}

	std::size_t offset() const noexcept { return _at; }
	std::size_t left() const noexcept { return _bytes.size() - _at; }

	// The next `count` bytes; `what` says what they were meant to hold when they are missing.
	std::span<const uint8_t> take(std::size_t count, const char* what) {
		if(count > left())
			_view->fail(std::string(what) + " needs " + std::to_string(count) + " bytes at byte " + std::to_string(_at) + ", but only " +
				std::to_string(left()) + " are left");

		const std::span<const uint8_t> out = _bytes.subspan(_at, count);

		_at += count;

		return out;
	}

	template<typename T>
		requires std::is_arithmetic_v<T>
	T read(const char* what) {
		T value;

		std::memcpy(&value, take(sizeof(T), what).data(), sizeof(T));

		return value;
	}

	[[noreturn]] void fail(const std::string& problem) const { _view->fail(problem); }

private:
	std::span<const uint8_t> _bytes;
	const Field* _view;
	std::size_t _at = 0;
};

} // namespace slughorn::serial::detail
