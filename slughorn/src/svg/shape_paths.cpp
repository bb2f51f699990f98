// Basic shapes: lengths resolved against the viewport, then moveto/lineto/arc steps.

#include "svg/shape_paths.hpp"

#include <algorithm>
#include <cmath>

#include "svg/elliptical_arc.hpp"
#include "svg/length_value.hpp"
#include "svg/number_scanner.hpp"

namespace slughorn::svg {

namespace {

// Which viewport size a percentage refers to.
enum class Axis { X, Y, Diagonal };

class Lengths {
public:
	explicit Lengths(const ShapeInput& input): _input(input) {}

	// The attribute as user units (`fallback` when absent); records the first malformed one.
	double get(const char* name, Axis axis, double fallback = 0) {
		const std::optional<std::string_view> text = _input.attribute(name);

		if(!text) return fallback;

		const std::optional<double> v = parseLength(*text, base(axis));

		if(!v) {
			if(!error) error = std::string("malformed ") + name + " '" + std::string(*text) + "'";

			return fallback;
		}

		return *v;
	}

	bool present(const char* name) const { return _input.attribute(name).has_value(); }

	// A negative size is an error; records it.
	bool nonNegative(const char* name, double v) {
		if(v < 0 && !error) error = std::string("negative ") + name;

		return v >= 0;
	}

	std::optional<std::string> error;

private:
	double base(Axis axis) const {
		if(axis == Axis::X) return _input.viewportWidth;
		if(axis == Axis::Y) return _input.viewportHeight;

		const double w = _input.viewportWidth, h = _input.viewportHeight;

		return std::sqrt((w * w + h * h) / 2);
	}

	const ShapeInput& _input;
};

void rectPath(Lengths& l, canvas::Path& path) {
	const double x = l.get("x", Axis::X), y = l.get("y", Axis::Y);
	const double w = l.get("width", Axis::X), h = l.get("height", Axis::Y);
	double rx = l.get("rx", Axis::X, -1), ry = l.get("ry", Axis::Y, -1);

	if(l.error || !l.nonNegative("width", w) || !l.nonNegative("height", h) || w == 0 || h == 0) return;

	// An absent (or negative, like auto) radius takes the other's value; both clamp to half the sides.
	if(rx < 0) rx = ry;
	if(ry < 0) ry = rx;

	rx = std::clamp(rx, 0.0, w / 2);
	ry = std::clamp(ry, 0.0, h / 2);

	if(rx == 0 || ry == 0) {
		path.moveTo(cv(x), cv(y));
		path.lineTo(cv(x + w), cv(y));
		path.lineTo(cv(x + w), cv(y + h));
		path.lineTo(cv(x), cv(y + h));
		path.closePath();
		return;
	}

	path.moveTo(cv(x + rx), cv(y));
	path.lineTo(cv(x + w - rx), cv(y));
	appendEllipticalArc(path, x + w - rx, y, rx, ry, 0, false, true, x + w, y + ry);
	path.lineTo(cv(x + w), cv(y + h - ry));
	appendEllipticalArc(path, x + w, y + h - ry, rx, ry, 0, false, true, x + w - rx, y + h);
	path.lineTo(cv(x + rx), cv(y + h));
	appendEllipticalArc(path, x + rx, y + h, rx, ry, 0, false, true, x, y + h - ry);
	path.lineTo(cv(x), cv(y + ry));
	appendEllipticalArc(path, x, y + ry, rx, ry, 0, false, true, x + rx, y);
	path.closePath();
}

// Circles and ellipses start at (cx + rx, cy) and run clockwise on screen (SVG 2).
void ellipsePath(double cx, double cy, double rx, double ry, canvas::Path& path) {
	path.moveTo(cv(cx + rx), cv(cy));
	appendEllipticalArc(path, cx + rx, cy, rx, ry, 0, false, true, cx - rx, cy);
	appendEllipticalArc(path, cx - rx, cy, rx, ry, 0, false, true, cx + rx, cy);
	path.closePath();
}

std::optional<std::string> pointsPath(std::string_view points, bool close, canvas::Path& path) {
	NumberScanner scan(points);
	bool first = true;

	scan.skipSpaces();

	while(!scan.atEnd()) {
		const std::optional<double> x = scan.number();

		scan.skipSeparators();

		const std::optional<double> y = x ? scan.number() : std::nullopt;

		if(!y) {
			if(close && !first) path.closePath();

			return "malformed points at offset " + std::to_string(scan.position());
		}

		if(first) path.moveTo(cv(*x), cv(*y));
		else path.lineTo(cv(*x), cv(*y));

		first = false;
		scan.skipSeparators();
	}

	if(close && !first) path.closePath();

	return std::nullopt;
}

} // namespace

bool isBasicShape(std::string_view element) {
	return element == "rect" || element == "circle" || element == "ellipse" || element == "line" ||
		element == "polyline" || element == "polygon";
}

std::optional<std::string> shapePath(std::string_view element, const ShapeInput& input, canvas::Path& path) {
	Lengths l(input);

	if(element == "rect") {
		rectPath(l, path);
	} else if(element == "circle") {
		const double cx = l.get("cx", Axis::X), cy = l.get("cy", Axis::Y), r = l.get("r", Axis::Diagonal);

		if(!l.error && l.nonNegative("r", r) && r > 0) ellipsePath(cx, cy, r, r, path);
	} else if(element == "ellipse") {
		const double cx = l.get("cx", Axis::X), cy = l.get("cy", Axis::Y);
		double rx = l.get("rx", Axis::X, -1), ry = l.get("ry", Axis::Y, -1);

		// SVG 2: an absent radius is auto, the other's value.
		if(!l.present("rx")) rx = ry;
		if(!l.present("ry")) ry = rx;

		if(!l.error && l.nonNegative("rx", rx) && l.nonNegative("ry", ry) && rx > 0 && ry > 0)
			ellipsePath(cx, cy, rx, ry, path);
	} else if(element == "line") {
		const double x1 = l.get("x1", Axis::X), y1 = l.get("y1", Axis::Y);
		const double x2 = l.get("x2", Axis::X), y2 = l.get("y2", Axis::Y);

		if(!l.error) {
			path.moveTo(cv(x1), cv(y1));
			path.lineTo(cv(x2), cv(y2));
		}
	} else {
		const std::optional<std::string_view> points = input.attribute("points");

		return points ? pointsPath(*points, element == "polygon", path) : std::nullopt;
	}

	return l.error;
}

} // namespace slughorn::svg
