// viewBox fitting: scale per axis (none), or the smaller (meet) or larger (slice) uniform scale,
// aligned at min, mid or max on each axis.

#include "svg/viewport.hpp"

#include <algorithm>
#include <string>

#include "svg/number_scanner.hpp"

namespace slughorn::svg {

std::optional<ViewBox> parseViewBox(std::string_view text) {
	NumberScanner scan(text);
	double v[4];

	scan.skipSpaces();

	for(double& value : v) {
		const std::optional<double> n = scan.number();

		if(!n) return std::nullopt;

		value = *n;
		scan.skipSeparators();
	}

	if(!scan.atEnd() || !(v[2] > 0) || !(v[3] > 0)) return std::nullopt;

	return ViewBox{v[0], v[1], v[2], v[3]};
}

std::optional<Affine> viewBoxTransform(const ViewBox& box, double width, double height, std::string_view text) {
	NumberScanner scan(text);
	std::string words[3];
	int count = 0;

	scan.skipSpaces();

	while(!scan.atEnd() && count < 3) {
		const std::size_t start = scan.position();

		while(!scan.atEnd() && !isSpace(scan.peek())) scan.advance();

		words[count++] = std::string(text.substr(start, scan.position() - start));
		scan.skipSpaces();
	}

	if(!scan.atEnd()) return std::nullopt;

	int first = count > 0 && words[0] == "defer" ? 1 : 0;
	const std::string align = first < count ? words[first++] : "xMidYMid";
	const std::string mode = first < count ? words[first++] : "meet";

	if(first != count || (mode != "meet" && mode != "slice")) return std::nullopt;

	double sx = width / box.width;
	double sy = height / box.height;

	if(align == "none") return Affine{sx, 0, 0, sy, -box.x * sx, -box.y * sy};

	if(align.size() != 8 || align[0] != 'x' || align[4] != 'Y') return std::nullopt;

	const auto fraction = [](std::string_view a) -> std::optional<double> {
		if(a == "Min") return 0.0;
		if(a == "Mid") return 0.5;
		if(a == "Max") return 1.0;

		return std::nullopt;
	};
	const std::optional<double> fx = fraction(std::string_view(align).substr(1, 3));
	const std::optional<double> fy = fraction(std::string_view(align).substr(5, 3));

	if(!fx || !fy) return std::nullopt;

	const double s = mode == "meet" ? std::min(sx, sy) : std::max(sx, sy);
	const double tx = (width - box.width * s) * *fx - box.x * s;
	const double ty = (height - box.height * s) * *fy - box.y * s;

	return Affine{s, 0, 0, s, tx, ty};
}

} // namespace slughorn::svg
