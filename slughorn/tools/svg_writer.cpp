#include "svg_writer.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "png_writer.hpp"

namespace slughorn::cli {

SvgDocument::SvgDocument(const std::string& path, double left, double bottom, double width, double height, double pixel,
	const std::string& comment, const std::optional<Color>& background)
	: _path(path), _file(path, std::ios::trunc) {
	const double top = bottom + height;

	// y is up in the box and down in SVG: the group flips it, the viewBox spans [-top, -bottom].
	_file << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width / pixel << "\" height=\"" << height / pixel << "\" viewBox=\""
		  << left << " " << -top << " " << width << " " << height << "\">\n"
		  << "<!-- " << comment << " -->\n";

	if(background && background->a > 0)
		_file << "<rect x=\"" << left << "\" y=\"" << -top << "\" width=\"" << width << "\" height=\"" << height << "\" fill=\""
			  << hexColor(*background) << "\" fill-opacity=\"" << background->a << "\"/>\n";

	_file << "<g transform=\"scale(1,-1)\">\n";
}

void SvgDocument::close() {
	_file << "</g>\n</svg>\n";
	_file.close();

	if(!_file) throw std::runtime_error("cannot write '" + _path + "'");
}

std::string pathData(const Curves& curves, double x, double y, double scale) {
	std::ostringstream d;
	const Curve* start = nullptr; // the first curve of the open subpath
	const Curve* last = nullptr;

	const auto point = [&](slug_t px, slug_t py) { d << x + double(px) * scale << " " << y + double(py) * scale; };

	for(const Curve& c : curves) {
		if(!last || c.x1 != last->x3 || c.y1 != last->y3) {
			d << (last ? " M " : "M ");
			point(c.x1, c.y1);
			start = &c;
		}

		d << " Q ";
		point(c.x2, c.y2);
		d << " ";
		point(c.x3, c.y3);
		last = &c;

		if(c.x3 == start->x1 && c.y3 == start->y1) {
			d << " Z";
			last = nullptr;
		}
	}

	return d.str();
}

std::string hexColor(const Color& color) {
	char text[8];

	std::snprintf(text, sizeof(text), "#%02x%02x%02x", coverageToInk(color.r), coverageToInk(color.g), coverageToInk(color.b));

	return text;
}

} // namespace slughorn::cli
