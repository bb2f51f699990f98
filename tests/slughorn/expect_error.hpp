#pragma once

// expectThrowsWith(f, fragment): f() throws a std::exception whose message contains fragment.

#include <exception>
#include <string>

#include <gtest/gtest.h>

namespace slughorn::test {

template<typename F>
void expectThrowsWith(F&& f, const std::string& fragment) {
	try {
		f();
		ADD_FAILURE() << "no exception; expected one mentioning '" << fragment << "'";
	} catch(const std::exception& e) {
		EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
	}
}

} // namespace slughorn::test
