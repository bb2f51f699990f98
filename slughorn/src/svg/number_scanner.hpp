#pragma once

// The SVG/CSS number grammar (sign, digits, fraction, exponent) over a string, with the
// comma-and-whitespace separators that path data, transforms and point lists share.

#include <cstddef>
#include <optional>
#include <string_view>

namespace slughorn::svg {

class NumberScanner {
public:
	explicit NumberScanner(std::string_view text): _text(text) {}

	// Skips whitespace and at most one comma (with whitespace around it).
	void skipSeparators();
	void skipSpaces();
	// A number at the current position (no separators skipped); nothing (position unchanged)
	// when none starts here or it is not finite.
	std::optional<double> number();
	// An arc flag: a single '0' or '1', which may be followed directly by the next number.
	std::optional<bool> flag();

	bool atEnd() const { return _pos >= _text.size(); }
	char peek() const { return atEnd() ? '\0' : _text[_pos]; }
	void advance() { _pos++; }
	std::size_t position() const { return _pos; }
	std::string_view rest() const { return _text.substr(_pos); }

private:
	std::string_view _text;
	std::size_t _pos = 0;
};

// True for the XML whitespace characters.
bool isSpace(char c);

// s without leading and trailing whitespace.
std::string_view trim(std::string_view s);

} // namespace slughorn::svg
