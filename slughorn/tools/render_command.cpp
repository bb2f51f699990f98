#include "render_command.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstdint>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string_view>

#include "key_argument.hpp"
#include "png_writer.hpp"
#include "slughorn/atlas.hpp"
#include "slughorn/freetype.hpp"
#include "slughorn/grid_frame.hpp"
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

struct RenderOptions {
	std::string source;
	uint32_t key = 0;
	std::string output;
	uint32_t size = DEFAULT_SIZE;
	double margin = DEFAULT_MARGIN;
	bool reference = false;
};

bool endsWithNoCase(std::string_view text, std::string_view suffix) {
	return text.size() >= suffix.size() &&
		std::equal(suffix.begin(), suffix.end(), text.end() - static_cast<std::ptrdiff_t>(suffix.size()),
			[](char a, char b) { return std::tolower(static_cast<unsigned char>(a)) == std::tolower(static_cast<unsigned char>(b)); });
}

bool isAtlasFile(std::string_view path) {
	return endsWithNoCase(path, ".slug") || endsWithNoCase(path, ".slugb");
}

uint32_t parseSize(const std::string& text) {
	uint32_t value = 0;
	const char* end = text.data() + text.size();
	const auto [stop, error] = std::from_chars(text.data(), end, value);

	if(error != std::errc() || stop != end || value == 0 || value > MAX_SIZE)
		throw UsageError("--size wants an integer in [1, " + std::to_string(MAX_SIZE) + "], not '" + text + "'");

	return value;
}

double parseMargin(const std::string& text) {
	double value = 0;
	const char* end = text.data() + text.size();
	const auto [stop, error] = std::from_chars(text.data(), end, value);

	if(error != std::errc() || stop != end || !(value >= 0.0 && value < MAX_MARGIN))
		throw UsageError("--margin wants a fraction in [0, 0.5), not '" + text + "'");

	return value;
}

// --name VALUE or --name=VALUE; `i` moves past what was consumed.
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

RenderOptions parseOptions(const std::vector<std::string>& args) {
	RenderOptions options;
	std::vector<std::string> positional;

	for(std::size_t i = 0; i < args.size(); i++) {
		const std::string& arg = args[i];

		if(const auto size = optionValue(args, i, "--size")) options.size = parseSize(*size);
		else if(const auto margin = optionValue(args, i, "--margin")) options.margin = parseMargin(*margin);
		else if(arg == "--reference") options.reference = true;
		else if(arg.size() > 1 && arg[0] == '-') throw UsageError("unknown option '" + arg + "'");
		else positional.push_back(arg);
	}

	if(positional.size() != 3)
		throw UsageError("expected <font> <key> <out.png>, got " + std::to_string(positional.size()) + " argument(s)");

	options.source = positional[0];
	options.key = parseKeyArgument(positional[1]);
	options.output = positional[2];

	return options;
}

// A square frame of `size` pixels showing the shape's em box (the em square for an empty shape)
// centered, its larger side spanning size * (1 - 2 margin) pixels.
GridFrame glyphFrame(const Shape& shape, uint32_t size, double margin) {
	const bool hasBox = shape.width > 0 || shape.height > 0;
	const double left = hasBox ? shape.bearingX : 0.0;
	const double top = hasBox ? shape.bearingY : 1.0;
	const double width = hasBox ? shape.width : 1.0;
	const double height = hasBox ? shape.height : 1.0;
	const double pixels = static_cast<double>(size);
	const double pixelsPerEm = pixels * (1.0 - 2.0 * margin) / std::max(width, height);
	const double halfView = pixels * 0.5 / pixelsPerEm;

	return {left + width * 0.5 - halfView, top - height * 0.5 + halfView, pixelsPerEm, size, size};
}

// Curves evaluated per pixel, averaged over the frame: the pixel centers renderFrame() uses.
double meanCurvesPerPixel(const render::Sampler& sampler, const GridFrame& frame, bool banded) {
	const Shape& shape = sampler.shape();
	const slug_t pixelsPerUnit = cv(frame.pixelsPerEm * static_cast<double>(shape.frameSize));
	uint64_t total = 0;

	for(uint32_t row = 0; row < frame.height; row++) {
		const double y = frame.top - (static_cast<double>(row) + 0.5) / frame.pixelsPerEm;

		for(uint32_t col = 0; col < frame.width; col++) {
			const double x = frame.left + (static_cast<double>(col) + 0.5) / frame.pixelsPerEm;
			slug_t localX = 0;
			slug_t localY = 0;

			shape.toLocal(x, y, localX, localY);
			total += (banded ? sampler.renderLocalBanded(localX, localY, pixelsPerUnit)
					: sampler.renderLocal(localX, localY, pixelsPerUnit)).iters;
		}
	}

	return static_cast<double>(total) / (static_cast<double>(frame.width) * static_cast<double>(frame.height));
}

} // namespace

int runRender(const std::vector<std::string>& args) {
	const RenderOptions options = parseOptions(args);

	if(isAtlasFile(options.source))
		throw std::runtime_error("'" + options.source + "': reading atlas files needs serialization (not built yet)");

	const Key key(options.key);
	Atlas atlas;
	freetype::LoadConfig config;

	config.log = [](int level, const std::string& message) {
		if(level >= freetype::LOG_WARN) std::cerr << "warning: " << message << "\n";
	};

	freetype::loadFontGlyphs(options.source, {options.key}, atlas, config);

	if(!atlas.getShape(key)) throw std::runtime_error("font '" + options.source + "' has no glyph for " + key.str());

	atlas.build();

	const render::Sampler sampler = render::decode(atlas, key);
	const GridFrame frame = glyphFrame(sampler.shape(), options.size, options.margin);
	const bool banded = !options.reference;

	writeCoveragePng(sampler.renderFrame(frame, banded), options.output);

	std::ostringstream line;
	line << options.output << ": " << key.str() << " from " << options.source << ", " << frame.width << "x" << frame.height
		 << " px, " << std::fixed << std::setprecision(1) << frame.pixelsPerEm << " px/em, "
		 << sampler.shape().curves.size() << " curves, " << std::setprecision(2)
		 << meanCurvesPerPixel(sampler, frame, banded) << " curves/pixel (" << (banded ? "banded" : "reference") << ")";

	std::cout << line.str() << "\n";

	return 0;
}

} // namespace slughorn::cli
