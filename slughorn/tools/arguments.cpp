#include "arguments.hpp"

#include <charconv>
#include <cmath>

#include "usage_error.hpp"

namespace slughorn::cli {

std::optional<std::string> optionValue(const std::vector<std::string>& args, std::size_t& i, std::string_view name) {
	const std::string& arg = args[i];

	if(arg == name) {
		if(i + 1 >= args.size()) throw UsageError(std::string(name) + " needs a value");

		return args[++i];
	}

	if(arg.size() > name.size() && arg.compare(0, name.size(), name) == 0 && arg[name.size()] == '=')
		return arg.substr(name.size() + 1);

	return std::nullopt;
}

uint32_t parseInteger(const std::string& text, std::string_view option, uint32_t min, uint32_t max) {
	uint32_t value = 0;
	const char* end = text.data() + text.size();
	const auto [stop, error] = std::from_chars(text.data(), end, value);

	if(error != std::errc() || stop != end || value < min || value > max)
		throw UsageError(std::string(option) + " wants an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "], not '" + text + "'");

	return value;
}

double parseNumber(const std::string& text, std::string_view option) {
	double value = 0;
	const char* end = text.data() + text.size();
	const auto [stop, error] = std::from_chars(text.data(), end, value);

	if(error != std::errc() || stop != end || !std::isfinite(value))
		throw UsageError(std::string(option) + " wants a number, not '" + text + "'");

	return value;
}

render::Quality parseQuality(const std::string& text) {
	if(text == "rays") return render::Quality::Rays;
	if(text == "exact") return render::Quality::Exact;

	throw UsageError("--quality wants rays (two rays per pixel) or exact (the area inside each pixel), not '" + text + "'");
}

Color parseColor(const std::string& text, std::string_view option) {
	const std::string_view hex = std::string_view(text).substr(text.starts_with('#') ? 1 : 0);
	const auto bad = [&]() { return UsageError(std::string(option) + " wants a color RRGGBB or RRGGBBAA, not '" + text + "'"); };

	if(hex.size() != 6 && hex.size() != 8) throw bad();

	slug_t channels[4] = {0, 0, 0, 1};

	for(std::size_t c = 0; c < hex.size() / 2; c++) {
		unsigned value = 0;
		const char* first = hex.data() + 2 * c;
		const auto [stop, error] = std::from_chars(first, first + 2, value, 16);

		if(error != std::errc() || stop != first + 2) throw bad();

		channels[c] = cv(value / 255.0);
	}

	return {channels[0], channels[1], channels[2], channels[3]};
}

bool isOption(const std::string& arg) {
	return arg.size() > 1 && arg[0] == '-';
}

void rejectOption(const std::string& arg) {
	if(arg == "-h" || arg == "--help") throw HelpRequested();

	throw UsageError("unknown option '" + arg + "'");
}

void expectPositional(const std::vector<std::string>& positional, std::size_t min, std::size_t max, std::string_view expected) {
	if(positional.size() < min || positional.size() > max)
		throw UsageError("expected " + std::string(expected) + ", got " + std::to_string(positional.size()) + " argument(s)");
}

} // namespace slughorn::cli
