// Transform lists: name "(" numbers ")" repeated, with optional separators between them.

#include "svg/transform_list.hpp"

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "svg/number_scanner.hpp"

namespace slughorn::svg {

namespace {

constexpr double DEGREES = std::numbers::pi / 180;

// The transform one function names, or nothing when its argument count is wrong.
std::optional<Affine> function(std::string_view name, const std::vector<double>& v) {
	const std::size_t n = v.size();

	if(name == "matrix" && n == 6) return Affine{v[0], v[1], v[2], v[3], v[4], v[5]};
	if(name == "translate" && (n == 1 || n == 2)) return Affine::translation(v[0], n == 2 ? v[1] : 0);
	if(name == "scale" && (n == 1 || n == 2)) return Affine::scaling(v[0], n == 2 ? v[1] : v[0]);

	if(name == "rotate" && (n == 1 || n == 3)) {
		const double c = std::cos(v[0] * DEGREES);
		const double s = std::sin(v[0] * DEGREES);
		const Affine rotation{c, s, -s, c, 0, 0};

		if(n == 1) return rotation;

		// rotate(a, cx, cy) = translate(cx, cy) rotate(a) translate(-cx, -cy).
		return Affine::translation(v[1], v[2]) * rotation * Affine::translation(-v[1], -v[2]);
	}

	if(name == "skewX" && n == 1) return Affine{1, 0, std::tan(v[0] * DEGREES), 1, 0, 0};
	if(name == "skewY" && n == 1) return Affine{1, std::tan(v[0] * DEGREES), 0, 1, 0, 0};

	return std::nullopt;
}

bool isLetter(char c) {
	return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z');
}

} // namespace

std::optional<Affine> parseTransformList(std::string_view text) {
	NumberScanner scan(text);
	Affine total;

	scan.skipSpaces();

	while(!scan.atEnd()) {
		const std::size_t nameStart = scan.position();

		while(isLetter(scan.peek())) scan.advance();

		const std::string_view name = text.substr(nameStart, scan.position() - nameStart);

		scan.skipSpaces();

		if(name.empty() || scan.peek() != '(') return std::nullopt;

		scan.advance();

		std::vector<double> values;

		scan.skipSpaces();

		while(scan.peek() != ')') {
			const std::optional<double> v = scan.number();

			if(!v || values.size() == 6) return std::nullopt;

			values.push_back(*v);
			scan.skipSeparators();
		}

		scan.advance();

		const std::optional<Affine> step = function(name, values);

		if(!step) return std::nullopt;

		total = total * *step;
		scan.skipSeparators();
	}

	return total;
}

} // namespace slughorn::svg
