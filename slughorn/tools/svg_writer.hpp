#pragma once

#include <fstream>
#include <optional>
#include <string>

#include "slughorn/color.hpp"
#include "slughorn/curve.hpp"

namespace slughorn::cli {

// An SVG file over a y-up box of em-space (or pixel) units: the header sizes the picture at
// `pixel` units per screen pixel and flips y, so what out() receives is in the box's own
// coordinates. What `svg` and `text --svg` write.
class SvgDocument {
public:
	// The box [left, left + width] x [bottom, bottom + height]; `comment` goes on the second
	// line; `background` (straight alpha) fills the box first.
	SvgDocument(const std::string& path, double left, double bottom, double width, double height, double pixel,
		const std::string& comment, const std::optional<Color>& background);

	std::ostream& out() { return _file; }

	// Ends the document; throws std::runtime_error naming the path when it was not written.
	void close();

private:
	std::string _path;
	std::ofstream _file;
};

// The path data of `curves` mapped by p -> (x, y) + p * scale: "M x1 y1 Q x2 y2 x3 y3 ...", a new
// subpath where a curve does not start where the one before it ended, "Z" where a subpath is back
// at its start (closed contours: what a fill needs).
std::string pathData(const Curves& curves, double x, double y, double scale);

// "#rrggbb" of a color (its alpha left out).
std::string hexColor(const Color& color);

} // namespace slughorn::cli
