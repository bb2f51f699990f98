#include "svg_command.hpp"

#include <algorithm>
#include <iostream>
#include <stdexcept>

#include "arguments.hpp"
#include "atlas_source.hpp"
#include "key_argument.hpp"
#include "slughorn/render.hpp"
#include "svg_writer.hpp"
#include "usage_error.hpp"

namespace slughorn::cli {

namespace {

constexpr uint32_t DEFAULT_SIZE = 512;
constexpr uint32_t MAX_SIZE = 16384;
// Border around the shape box, as a fraction of its larger side.
constexpr double MARGIN = 0.1;

// Local band-space boundaries of one axis, in local units: where the band index changes.
std::vector<double> bandBoundaries(uint32_t bandMax, slug_t scale, slug_t offset, bool indirect, const std::vector<slug_t>& splits) {
	std::vector<double> out;

	if(scale == 0) return out;

	if(indirect) {
		for(slug_t s : splits) out.push_back((double(s) * (bandMax + 1) - offset) / scale);
	} else {
		for(uint32_t i = 1; i <= bandMax; i++) out.push_back((double(i) - offset) / scale);
	}

	return out;
}

} // namespace

int runSvg(const std::vector<std::string>& args) {
	uint32_t size = DEFAULT_SIZE;
	std::vector<std::string> positional;

	for(std::size_t i = 0; i < args.size(); i++) {
		if(const auto value = optionValue(args, i, "--size")) size = parseInteger(*value, "--size", 1, MAX_SIZE);
		else if(isOption(args[i])) rejectOption(args[i]);
		else positional.push_back(args[i]);
	}

	expectPositional(positional, 2, 3, "<atlas> <key> [out.svg]");

	const Key key = parseKeyArgument(positional[1]);
	const Atlas atlas = openAtlas(positional[0], key);

	if(!atlas.getShape(key)) throw std::runtime_error("'" + positional[0] + "' has no shape " + key.str());

	const render::Sampler sampler = render::decode(atlas, key);
	const Shape& s = sampler.shape();
	const std::string output = positional.size() == 3 ? positional[2] : key.str() + ".svg";
	const double fx = s.frameX;
	const double fy = s.frameY;
	const double fs = s.frameSize;
	const auto emX = [&](double local) { return fx + local * fs; };
	const auto emY = [&](double local) { return fy + local * fs; };
	const double boxW = s.width > 0 ? double(s.width) : 1.0;
	const double boxH = s.height > 0 ? double(s.height) : 1.0;
	const double pad = MARGIN * std::max(boxW, boxH);
	const double left = double(s.bearingX) - pad;
	const double top = (s.height > 0 ? double(s.bearingY) : 1.0) + pad;
	const double viewW = boxW + 2 * pad;
	const double viewH = boxH + 2 * pad;
	const double pixel = std::max(viewW, viewH) / size; // one screen pixel in em units
	SvgDocument document(output, left, top - viewH, viewW, viewH, pixel, key.str() + ": " + std::to_string(sampler.curves().size()) + " curves",
		Color{1, 1, 1, 1});
	std::ostream& svg = document.out();

	svg << "<rect x=\"" << s.bearingX << "\" y=\"" << double(s.bearingY) - double(s.height) << "\" width=\"" << s.width << "\" height=\""
		<< s.height << "\" fill=\"none\" stroke=\"#999\" stroke-width=\"" << pixel << "\"/>\n";

	for(double y : bandBoundaries(s.bandMaxY, s.bandScaleY, s.bandOffsetY, s.bandIndirectY, s.splitsY))
		svg << "<line x1=\"" << left << "\" y1=\"" << emY(y) << "\" x2=\"" << left + viewW << "\" y2=\"" << emY(y)
			<< "\" stroke=\"red\" stroke-dasharray=\"" << 4 * pixel << "\" stroke-width=\"" << pixel << "\"/>\n";

	for(double x : bandBoundaries(s.bandMaxX, s.bandScaleX, s.bandOffsetX, s.bandIndirectX, s.splitsX))
		svg << "<line x1=\"" << emX(x) << "\" y1=\"" << top - viewH << "\" x2=\"" << emX(x) << "\" y2=\"" << top
			<< "\" stroke=\"red\" stroke-dasharray=\"" << 4 * pixel << "\" stroke-width=\"" << pixel << "\"/>\n";

	for(const Curve& c : sampler.curves()) {
		svg << "<path d=\"" << pathData({c}, fx, fy, fs) << "\" fill=\"none\" stroke=\"#06c\" stroke-width=\"" << 1.5 * pixel << "\"/>\n"
			<< "<circle cx=\"" << emX(c.x1) << "\" cy=\"" << emY(c.y1) << "\" r=\"" << 2 * pixel << "\"/>\n"
			<< "<rect x=\"" << emX(c.x2) - 1.5 * pixel << "\" y=\"" << emY(c.y2) - 1.5 * pixel << "\" width=\"" << 3 * pixel
			<< "\" height=\"" << 3 * pixel << "\" fill=\"#f80\"/>\n";
	}

	document.close();

	std::cout << output << ": " << key.str() << ", " << sampler.curves().size() << " curves, " << s.bandMaxY + 1 << " x "
			  << s.bandMaxX + 1 << " band slots\n";

	return 0;
}

} // namespace slughorn::cli
