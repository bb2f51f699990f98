// CSS colors: keywords from a sorted table, hex digits, and the functional notations.

#include "svg/color_value.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "svg/number_scanner.hpp"

namespace slughorn::svg {

namespace {

struct NamedColor {
	std::string_view name;
	uint32_t rgb;
};

// CSS Color 3's extended color keywords, sorted by name (binary search).
constexpr NamedColor NAMED_COLORS[] = {{"aliceblue", 0xf0f8ff}, {"antiquewhite", 0xfaebd7}, {"aqua", 0x00ffff},
	{"aquamarine", 0x7fffd4}, {"azure", 0xf0ffff}, {"beige", 0xf5f5dc}, {"bisque", 0xffe4c4}, {"black", 0x000000},
	{"blanchedalmond", 0xffebcd}, {"blue", 0x0000ff}, {"blueviolet", 0x8a2be2}, {"brown", 0xa52a2a},
	{"burlywood", 0xdeb887}, {"cadetblue", 0x5f9ea0}, {"chartreuse", 0x7fff00}, {"chocolate", 0xd2691e},
	{"coral", 0xff7f50}, {"cornflowerblue", 0x6495ed}, {"cornsilk", 0xfff8dc}, {"crimson", 0xdc143c},
	{"cyan", 0x00ffff}, {"darkblue", 0x00008b}, {"darkcyan", 0x008b8b}, {"darkgoldenrod", 0xb8860b},
	{"darkgray", 0xa9a9a9}, {"darkgreen", 0x006400}, {"darkgrey", 0xa9a9a9}, {"darkkhaki", 0xbdb76b},
	{"darkmagenta", 0x8b008b}, {"darkolivegreen", 0x556b2f}, {"darkorange", 0xff8c00}, {"darkorchid", 0x9932cc},
	{"darkred", 0x8b0000}, {"darksalmon", 0xe9967a}, {"darkseagreen", 0x8fbc8f}, {"darkslateblue", 0x483d8b},
	{"darkslategray", 0x2f4f4f}, {"darkslategrey", 0x2f4f4f}, {"darkturquoise", 0x00ced1}, {"darkviolet", 0x9400d3},
	{"deeppink", 0xff1493}, {"deepskyblue", 0x00bfff}, {"dimgray", 0x696969}, {"dimgrey", 0x696969},
	{"dodgerblue", 0x1e90ff}, {"firebrick", 0xb22222}, {"floralwhite", 0xfffaf0}, {"forestgreen", 0x228b22},
	{"fuchsia", 0xff00ff}, {"gainsboro", 0xdcdcdc}, {"ghostwhite", 0xf8f8ff}, {"gold", 0xffd700},
	{"goldenrod", 0xdaa520}, {"gray", 0x808080}, {"green", 0x008000}, {"greenyellow", 0xadff2f}, {"grey", 0x808080},
	{"honeydew", 0xf0fff0}, {"hotpink", 0xff69b4}, {"indianred", 0xcd5c5c}, {"indigo", 0x4b0082}, {"ivory", 0xfffff0},
	{"khaki", 0xf0e68c}, {"lavender", 0xe6e6fa}, {"lavenderblush", 0xfff0f5}, {"lawngreen", 0x7cfc00},
	{"lemonchiffon", 0xfffacd}, {"lightblue", 0xadd8e6}, {"lightcoral", 0xf08080}, {"lightcyan", 0xe0ffff},
	{"lightgoldenrodyellow", 0xfafad2}, {"lightgray", 0xd3d3d3}, {"lightgreen", 0x90ee90}, {"lightgrey", 0xd3d3d3},
	{"lightpink", 0xffb6c1}, {"lightsalmon", 0xffa07a}, {"lightseagreen", 0x20b2aa}, {"lightskyblue", 0x87cefa},
	{"lightslategray", 0x778899}, {"lightslategrey", 0x778899}, {"lightsteelblue", 0xb0c4de},
	{"lightyellow", 0xffffe0}, {"lime", 0x00ff00}, {"limegreen", 0x32cd32}, {"linen", 0xfaf0e6},
	{"magenta", 0xff00ff}, {"maroon", 0x800000}, {"mediumaquamarine", 0x66cdaa}, {"mediumblue", 0x0000cd},
	{"mediumorchid", 0xba55d3}, {"mediumpurple", 0x9370db}, {"mediumseagreen", 0x3cb371},
	{"mediumslateblue", 0x7b68ee}, {"mediumspringgreen", 0x00fa9a}, {"mediumturquoise", 0x48d1cc},
	{"mediumvioletred", 0xc71585}, {"midnightblue", 0x191970}, {"mintcream", 0xf5fffa}, {"mistyrose", 0xffe4e1},
	{"moccasin", 0xffe4b5}, {"navajowhite", 0xffdead}, {"navy", 0x000080}, {"oldlace", 0xfdf5e6},
	{"olive", 0x808000}, {"olivedrab", 0x6b8e23}, {"orange", 0xffa500}, {"orangered", 0xff4500},
	{"orchid", 0xda70d6}, {"palegoldenrod", 0xeee8aa}, {"palegreen", 0x98fb98}, {"paleturquoise", 0xafeeee},
	{"palevioletred", 0xdb7093}, {"papayawhip", 0xffefd5}, {"peachpuff", 0xffdab9}, {"peru", 0xcd853f},
	{"pink", 0xffc0cb}, {"plum", 0xdda0dd}, {"powderblue", 0xb0e0e6}, {"purple", 0x800080}, {"red", 0xff0000},
	{"rosybrown", 0xbc8f8f}, {"royalblue", 0x4169e1}, {"saddlebrown", 0x8b4513}, {"salmon", 0xfa8072},
	{"sandybrown", 0xf4a460}, {"seagreen", 0x2e8b57}, {"seashell", 0xfff5ee}, {"sienna", 0xa0522d},
	{"silver", 0xc0c0c0}, {"skyblue", 0x87ceeb}, {"slateblue", 0x6a5acd}, {"slategray", 0x708090},
	{"slategrey", 0x708090}, {"snow", 0xfffafa}, {"springgreen", 0x00ff7f}, {"steelblue", 0x4682b4},
	{"tan", 0xd2b48c}, {"teal", 0x008080}, {"thistle", 0xd8bfd8}, {"tomato", 0xff6347}, {"turquoise", 0x40e0d0},
	{"violet", 0xee82ee}, {"wheat", 0xf5deb3}, {"white", 0xffffff}, {"whitesmoke", 0xf5f5f5}, {"yellow", 0xffff00},
	{"yellowgreen", 0x9acd32}};

Color fromBytes(uint32_t r, uint32_t g, uint32_t b, double a = 1) {
	return {cv(r / 255.0), cv(g / 255.0), cv(b / 255.0), cv(a)};
}

std::string lower(std::string_view s) {
	std::string out(s);

	for(char& c : out) c = (c >= 'A' && c <= 'Z') ? char(c - 'A' + 'a') : c;

	return out;
}

int hexDigit(char c) {
	if(c >= '0' && c <= '9') return c - '0';
	if(c >= 'a' && c <= 'f') return c - 'a' + 10;
	if(c >= 'A' && c <= 'F') return c - 'A' + 10;

	return -1;
}

std::optional<Color> parseHex(std::string_view digits) {
	uint32_t v[8];

	if(digits.size() != 3 && digits.size() != 4 && digits.size() != 6 && digits.size() != 8) return std::nullopt;

	for(std::size_t i = 0; i < digits.size(); i++) {
		const int d = hexDigit(digits[i]);

		if(d < 0) return std::nullopt;

		v[i] = uint32_t(d);
	}

	if(digits.size() <= 4) {
		const double a = digits.size() == 4 ? v[3] * 17 / 255.0 : 1.0;

		return fromBytes(v[0] * 17, v[1] * 17, v[2] * 17, a);
	}

	const double a = digits.size() == 8 ? (v[6] * 16 + v[7]) / 255.0 : 1.0;

	return fromBytes(v[0] * 16 + v[1], v[2] * 16 + v[3], v[4] * 16 + v[5], a);
}

// One argument of rgb()/hsl(): a number, or a percentage when `percent` is set.
struct Argument {
	double value;
	bool percent;
};

// The comma-separated arguments inside "name(" ... ")", or nothing when malformed.
std::optional<std::vector<Argument>> functionArguments(std::string_view inside) {
	std::vector<Argument> out;
	NumberScanner scan(inside);

	scan.skipSpaces();

	while(!scan.atEnd()) {
		const std::optional<double> v = scan.number();

		if(!v) return std::nullopt;

		const bool percent = scan.peek() == '%';

		if(percent) scan.advance();

		out.push_back({*v, percent});
		scan.skipSpaces();

		if(scan.atEnd()) break;
		if(scan.peek() != ',') return std::nullopt;

		scan.advance();
		scan.skipSpaces();
	}

	return out;
}

double clamp01(double v) {
	return std::clamp(v, 0.0, 1.0);
}

double alphaOf(const Argument& a) {
	return clamp01(a.percent ? a.value / 100 : a.value);
}

double hueToRgb(double m1, double m2, double h) {
	h -= std::floor(h);

	if(h * 6 < 1) return m1 + (m2 - m1) * h * 6;
	if(h * 2 < 1) return m2;
	if(h * 3 < 2) return m1 + (m2 - m1) * (2.0 / 3 - h) * 6;

	return m1;
}

std::optional<Color> parseFunction(const std::string& name, std::string_view inside) {
	const auto args = functionArguments(inside);
	const bool alpha = name.back() == 'a';

	if(!args || args->size() != (alpha ? 4u : 3u)) return std::nullopt;

	const std::vector<Argument>& a = *args;
	const double opacity = alpha ? alphaOf(a[3]) : 1.0;

	if(name == "rgb" || name == "rgba") {
		// CSS 3: all three numbers or all three percentages.
		if(a[0].percent != a[1].percent || a[1].percent != a[2].percent) return std::nullopt;

		double c[3];

		for(std::size_t i = 0; i < 3; i++) c[i] = clamp01(a[i].percent ? a[i].value / 100 : a[i].value / 255);

		return Color{cv(c[0]), cv(c[1]), cv(c[2]), cv(opacity)};
	}

	// hsl: hue a number (degrees), saturation and lightness percentages (CSS 3's algorithm).
	if(a[0].percent || !a[1].percent || !a[2].percent) return std::nullopt;

	const double h = a[0].value / 360;
	const double s = clamp01(a[1].value / 100);
	const double l = clamp01(a[2].value / 100);
	const double m2 = l <= 0.5 ? l * (s + 1) : l + s - l * s;
	const double m1 = l * 2 - m2;

	return Color{cv(hueToRgb(m1, m2, h + 1.0 / 3)), cv(hueToRgb(m1, m2, h)), cv(hueToRgb(m1, m2, h - 1.0 / 3)), cv(opacity)};
}

} // namespace

std::optional<Color> parseColor(std::string_view text) {
	text = trim(text);

	if(text.empty()) return std::nullopt;
	if(text.front() == '#') return parseHex(text.substr(1));

	const std::size_t open = text.find('(');

	if(open != std::string_view::npos) {
		const std::string name = lower(trim(text.substr(0, open)));

		if(text.back() != ')' || (name != "rgb" && name != "rgba" && name != "hsl" && name != "hsla")) return std::nullopt;

		return parseFunction(name, text.substr(open + 1, text.size() - open - 2));
	}

	const std::string name = lower(text);

	if(name == "transparent") return Color{0, 0, 0, 0};

	const auto* end = std::end(NAMED_COLORS);
	const auto* it = std::lower_bound(std::begin(NAMED_COLORS), end, name,
		[](const NamedColor& c, const std::string& n) { return c.name < n; });

	if(it == end || it->name != name) return std::nullopt;

	return fromBytes(it->rgb >> 16, (it->rgb >> 8) & 0xff, it->rgb & 0xff);
}

} // namespace slughorn::svg
