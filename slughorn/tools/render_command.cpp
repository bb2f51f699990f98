#include "render_command.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "arguments.hpp"
#include "atlas_source.hpp"
#include "key_argument.hpp"
#include "png_writer.hpp"
#include "slughorn/atlas.hpp"
#include "slughorn/composite_render.hpp"
#include "slughorn/render.hpp"
#include "usage_error.hpp"

namespace slughorn::cli {

namespace {

constexpr uint32_t DEFAULT_SIZE = 256;
// Largest image side accepted (Cairo images stop at 32767; this keeps renders reasonable).
constexpr uint32_t MAX_SIZE = 16384;
constexpr double DEFAULT_MARGIN = 0.05;
// Margins of half the size or more leave no room for the glyph.
constexpr double MAX_MARGIN = 0.5;
// What a composite is drawn over.
constexpr Color WHITE{1, 1, 1, 1};

// The em-space window an N x N image covers.
struct EmWindow {
	double x0 = 0;
	double y0 = 0;
	double x1 = 1;
	double y1 = 1;
	uint32_t size = DEFAULT_SIZE;

	double pixelX(uint32_t col) const { return x0 + (col + 0.5) * (x1 - x0) / size; }
	double pixelY(uint32_t row) const { return y1 - (row + 0.5) * (y1 - y0) / size; }
	// Pixels per em for the anti-aliasing ramp (the geometric mean for a non-square window).
	double pixelsPerEm() const { return size / std::sqrt((x1 - x0) * (y1 - y0)); }
};

struct RenderOptions {
	std::string source;
	Key key;
	std::string png;
	std::string raw;
	uint32_t size = DEFAULT_SIZE;
	double margin = DEFAULT_MARGIN;
	bool reference = false;
	render::Quality quality = render::Quality::Rays;
	std::optional<EmWindow> emBox;
};

// A file name for a key: U+0041.png, or the name with unsafe characters replaced.
std::string defaultPngName(const Key& key) {
	std::string name = key.str();

	for(char& c : name)
		if(!std::isalnum(static_cast<unsigned char>(c)) && c != '+' && c != '-' && c != '_') c = '_';

	return name + ".png";
}

RenderOptions parseOptions(const std::vector<std::string>& args) {
	RenderOptions options;
	std::vector<std::string> positional;

	for(std::size_t i = 0; i < args.size(); i++) {
		const std::string& arg = args[i];

		if(const auto size = optionValue(args, i, "--size")) options.size = parseInteger(*size, "--size", 1, MAX_SIZE);
		else if(const auto margin = optionValue(args, i, "--margin")) {
			options.margin = parseNumber(*margin, "--margin");

			if(!(options.margin >= 0 && options.margin < MAX_MARGIN)) throw UsageError("--margin wants a fraction in [0, 0.5), not '" + *margin + "'");
		}
		else if(const auto raw = optionValue(args, i, "--raw")) options.raw = *raw;
		else if(arg == "--reference") options.reference = true;
		else if(const auto quality = optionValue(args, i, "--quality")) options.quality = parseQuality(*quality);
		else if(arg == "--em-box") {
			if(i + 4 >= args.size()) throw UsageError("--em-box needs four numbers: x0 y0 x1 y1");

			EmWindow box{parseNumber(args[i + 1], "--em-box"), parseNumber(args[i + 2], "--em-box"), parseNumber(args[i + 3], "--em-box"),
				parseNumber(args[i + 4], "--em-box")};

			if(!(box.x1 > box.x0 && box.y1 > box.y0)) throw UsageError("--em-box wants x0 < x1 and y0 < y1");

			options.emBox = box;
			i += 4;
		}
		else if(isOption(arg)) rejectOption(arg);
		else positional.push_back(arg);
	}

	expectPositional(positional, 2, 3, "<atlas> <key> [out.png]");
	options.source = positional[0];
	options.key = parseKeyArgument(positional[1]);

	if(positional.size() == 3) options.png = positional[2];
	else if(options.raw.empty()) options.png = defaultPngName(options.key);

	if(options.emBox) options.emBox->size = options.size;

	return options;
}

// A square window around an em box, its larger side spanning size * (1 - 2 margin) pixels.
EmWindow windowAround(const Quad& box, uint32_t size, double margin) {
	const double extent = std::max(double(box.width()), double(box.height()));
	const double half = 0.5 * (extent > 0 ? extent : 1.0) / (1.0 - 2.0 * margin);
	const double cx = 0.5 * (double(box.x0) + double(box.x1));
	const double cy = 0.5 * (double(box.y0) + double(box.y1));

	return {cx - half, cy - half, cx + half, cy + half, size};
}

// A shape's em box (the em square for an empty shape).
Quad emBox(const Shape& shape) {
	if(!(shape.width > 0 || shape.height > 0)) return {0, 0, 1, 1};

	return {shape.bearingX, shape.bearingY - shape.height, shape.bearingX + shape.width, shape.bearingY};
}

// Coverage of one shape per pixel of the window in `quality`; adds the curves evaluated to
// `iterations`.
std::vector<slug_t> coverage(const render::Sampler& sampler, const EmWindow& window, bool banded, render::Quality quality, uint64_t& iterations) {
	const Shape& shape = sampler.shape();
	const slug_t pixelsPerUnit = cv(window.pixelsPerEm() * double(shape.frameSize));
	std::vector<slug_t> out(std::size_t(window.size) * window.size);

	for(uint32_t row = 0; row < window.size; row++) {
		const double y = window.pixelY(row);

		for(uint32_t col = 0; col < window.size; col++) {
			slug_t localX = 0;
			slug_t localY = 0;

			shape.toLocal(window.pixelX(col), y, localX, localY);

			const render::Sample sample = quality == render::Quality::Exact ? sampler.renderLocalExact(localX, localY, pixelsPerUnit, banded) :
				(banded ? sampler.renderLocalBanded(localX, localY, pixelsPerUnit) : sampler.renderLocal(localX, localY, pixelsPerUnit));

			out[std::size_t(row) * window.size + col] = sample.fill;
			iterations += sample.iters;
		}
	}

	return out;
}

void writeRaw(const std::vector<slug_t>& pixels, const std::string& path) {
	static_assert(sizeof(slug_t) == 4);

	std::ofstream file(path, std::ios::binary | std::ios::trunc);

	// The host is little-endian (x86-64, ARM64 Linux), as the format asks.
	file.write(reinterpret_cast<const char*>(pixels.data()), static_cast<std::streamsize>(pixels.size() * sizeof(slug_t)));
	file.close();

	if(!file) throw std::runtime_error("cannot write '" + path + "'");
}

} // namespace

int runRender(const std::vector<std::string>& args) {
	const RenderOptions options = parseOptions(args);
	const Atlas atlas = openAtlas(options.source, options.key, GlyphForm::Color);
	const bool banded = !options.reference;
	const Shape* shape = atlas.getShape(options.key);
	const CompositeShape* composite = shape ? nullptr : atlas.getComposite(options.key);
	std::vector<slug_t> alpha;
	EmWindow window;
	// The image: window.size square for a shape; a composite keeps the window's aspect.
	uint32_t imageWidth = 0;
	uint32_t imageHeight = 0;
	double pixelsPerEm = 0;
	std::ostringstream stats;

	if(!shape && !composite) throw std::runtime_error("'" + options.source + "' has no shape or composite " + options.key.str());

	if(shape) {
		window = options.emBox ? *options.emBox : windowAround(emBox(*shape), options.size, options.margin);

		const render::Sampler sampler = render::decode(atlas, options.key);
		uint64_t iterations = 0;

		alpha = coverage(sampler, window, banded, options.quality, iterations);
		imageWidth = imageHeight = window.size;
		pixelsPerEm = window.pixelsPerEm();

		if(!options.png.empty()) writeCoveragePng({window.size, window.size, alpha}, options.png);

		stats << shape->curves.size() << " curves, " << std::fixed << std::setprecision(2) << double(iterations) / double(alpha.size()) << " curves/pixel ("
			  << (banded ? "banded" : "reference") << (options.quality == render::Quality::Exact ? ", exact" : "") << ")";
	}

	else {
		// renderComposite evaluates the banded shader path, with gradients, on square pixels: the
		// window's longer side spans --size pixels, so `--em-box 0 0 1 H/W` frames an SVG's viewport.
		if(options.reference) throw std::runtime_error("--reference evaluates shapes; " + options.key.str() + " is a composite");

		const std::optional<Quad> box = composite->boundingBox(atlas);

		window = options.emBox ? *options.emBox : windowAround(box ? *box : Quad{0, 0, 1, 1}, options.size, options.margin);
		pixelsPerEm = window.size / std::max(window.x1 - window.x0, window.y1 - window.y0);
		imageWidth = static_cast<uint32_t>(std::max(1.0, std::round((window.x1 - window.x0) * pixelsPerEm)));
		imageHeight = static_cast<uint32_t>(std::max(1.0, std::round((window.y1 - window.y0) * pixelsPerEm)));

		const render::ColorGrid image =
			render::renderComposite(atlas, *composite, GridFrame{window.x0, window.y1, pixelsPerEm, imageWidth, imageHeight}, options.quality);
		std::size_t curves = 0;

		for(const Color& pixel : image.pixels) alpha.push_back(pixel.a);

		for(const Layer& layer : composite->layers) {
			if(const Shape* layerShape = atlas.getShape(layer.key); layer.visible && layerShape) curves += layerShape->curves.size();
		}

		if(!options.png.empty()) writePng(colorSurface(image, WHITE).get(), options.png);

		stats << composite->size() << " layers, " << curves << " curves";
	}

	if(!options.raw.empty()) writeRaw(alpha, options.raw);

	std::cout << (options.png.empty() ? options.raw : options.png) << ": " << options.key.str() << " from " << options.source << ", "
			  << imageWidth << "x" << imageHeight << " px, " << std::fixed << std::setprecision(1) << pixelsPerEm << " px/em, "
			  << stats.str() << "\n";

	return 0;
}

} // namespace slughorn::cli
