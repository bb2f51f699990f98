// Lengths and numbers in attributes: the whole value must parse, else the caller reports it.

#include "svg/length_value.hpp"

#include "svg/number_scanner.hpp"

namespace slughorn::svg {

namespace {

// CSS's fixed ratios (96 px per inch) and its initial font size.
constexpr double PX_PER_INCH = 96;
constexpr double FONT_SIZE_PX = 16;
constexpr double EX_PER_EM = 0.5;

struct Unit {
	std::string_view name;
	double px;
};

constexpr Unit UNITS[] = {{"px", 1}, {"pt", PX_PER_INCH / 72}, {"pc", PX_PER_INCH / 6}, {"mm", PX_PER_INCH / 25.4},
	{"cm", PX_PER_INCH / 2.54}, {"in", PX_PER_INCH}, {"em", FONT_SIZE_PX}, {"ex", FONT_SIZE_PX * EX_PER_EM}};

} // namespace

std::optional<double> parseLength(std::string_view text, double percentBase) {
	NumberScanner scan(trim(text));
	const std::optional<double> value = scan.number();

	if(!value) return std::nullopt;

	const std::string_view unit = scan.rest();

	if(unit.empty()) return value;
	if(unit == "%") return *value / 100 * percentBase;

	for(const Unit& u : UNITS) {
		if(unit == u.name) return *value * u.px;
	}

	return std::nullopt;
}

std::optional<double> parseNumber(std::string_view text) {
	NumberScanner scan(trim(text));
	const std::optional<double> value = scan.number();

	return value && scan.atEnd() ? value : std::nullopt;
}

std::optional<double> parseFraction(std::string_view text) {
	NumberScanner scan(trim(text));
	const std::optional<double> value = scan.number();

	if(!value) return std::nullopt;
	if(scan.atEnd()) return value;
	if(scan.rest() == "%") return *value / 100;

	return std::nullopt;
}

} // namespace slughorn::svg
