// NumberScanner: one hand-written lexer for every numeric list in SVG (locale-independent).

#include "svg/number_scanner.hpp"

#include <charconv>
#include <cmath>
#include <string>

namespace slughorn::svg {

namespace {

bool isDigit(char c) {
	return c >= '0' && c <= '9';
}

} // namespace

bool isSpace(char c) {
	return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f';
}

std::string_view trim(std::string_view s) {
	while(!s.empty() && isSpace(s.front())) s.remove_prefix(1);
	while(!s.empty() && isSpace(s.back())) s.remove_suffix(1);

	return s;
}

void NumberScanner::skipSpaces() {
	while(!atEnd() && isSpace(_text[_pos])) _pos++;
}

void NumberScanner::skipSeparators() {
	skipSpaces();

	if(peek() == ',') {
		_pos++;
		skipSpaces();
	}
}

std::optional<double> NumberScanner::number() {
	std::size_t end = _pos;

	if(end < _text.size() && (_text[end] == '+' || _text[end] == '-')) end++;

	const std::size_t mantissa = end;

	while(end < _text.size() && isDigit(_text[end])) end++;

	if(end < _text.size() && _text[end] == '.') {
		end++;
		while(end < _text.size() && isDigit(_text[end])) end++;
	}

	// At least one digit ("." and "-" alone are not numbers).
	bool digits = false;

	for(std::size_t i = mantissa; i < end; i++) digits = digits || isDigit(_text[i]);

	if(!digits) return std::nullopt;

	// An exponent only when digits follow (so "1em" stays 1 then "em").
	if(end < _text.size() && (_text[end] == 'e' || _text[end] == 'E')) {
		std::size_t exponent = end + 1;

		if(exponent < _text.size() && (_text[exponent] == '+' || _text[exponent] == '-')) exponent++;

		if(exponent < _text.size() && isDigit(_text[exponent])) {
			end = exponent;
			while(end < _text.size() && isDigit(_text[end])) end++;
		}
	}

	// from_chars takes no '+'.
	const std::size_t from = _text[_pos] == '+' ? _pos + 1 : _pos;
	double value = 0;
	const auto [ptr, ec] = std::from_chars(_text.data() + from, _text.data() + end, value);

	if(ec != std::errc() || ptr != _text.data() + end || !std::isfinite(value)) return std::nullopt;

	_pos = end;

	return value;
}

std::optional<bool> NumberScanner::flag() {
	if(peek() == '0' || peek() == '1') return _text[_pos++] == '1';

	return std::nullopt;
}

} // namespace slughorn::svg
