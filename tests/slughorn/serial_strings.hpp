#pragma once

// Atlas files in memory, for the serialization tests.

#include <cstdint>
#include <span>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <slughorn/serial.hpp>

namespace slughorn::test {

inline std::string toJSON(const Atlas& atlas) {
	std::ostringstream out;

	serial::writeJSON(atlas, out);

	return out.str();
}

inline std::string toBinary(const Atlas& atlas) {
	std::ostringstream out;

	serial::writeBinary(atlas, out);

	return out.str();
}

inline Atlas fromString(const std::string& bytes, const std::string& source = "test") {
	return serial::read(std::span<const uint8_t>(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size()), source);
}

// The message of the ReadError that reading `bytes` (named `source`) throws; fails the test if none.
inline std::string readError(const std::string& bytes, const std::string& source) {
	try {
		fromString(bytes, source);
	} catch(const serial::ReadError& error) {
		return error.what();
	}

	ADD_FAILURE() << "no ReadError";

	return {};
}

} // namespace slughorn::test
