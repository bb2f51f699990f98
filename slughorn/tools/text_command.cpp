#include "text_command.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "arguments.hpp"
#include "atlas_source.hpp"
#include "font_face.hpp"
#include "png_writer.hpp"
#include "slughorn/composite_render.hpp"
#include "slughorn/freetype.hpp"
#include "slughorn/harfbuzz.hpp"
#include "slughorn/utf8.hpp"
#include "svg_writer.hpp"
#include "usage_error.hpp"

namespace slughorn::cli {

namespace {

constexpr double DEFAULT_SIZE = 48;
constexpr double MAX_SIZE = 4096;
// Largest image side (what Cairo holds comfortably).
constexpr uint32_t MAX_SIDE = 16384;
// The margin around the lines, in ems.
constexpr double MARGIN_EMS = 0.25;

struct TextOptions {
	std::string font;
	std::string text;
	std::string output;
	double size = DEFAULT_SIZE;
	std::optional<uint32_t> width;
	Color color{0, 0, 0, 1};
	Color background{1, 1, 1, 1};
	std::string features;
	render::Quality quality = render::Quality::Rays;
	bool svg = false;
	std::optional<bool> progress;
};

TextOptions parseOptions(const std::vector<std::string>& args) {
	TextOptions options;
	std::vector<std::string> positional;

	for(std::size_t i = 0; i < args.size(); i++) {
		const std::string& arg = args[i];

		if(const auto size = optionValue(args, i, "--size")) {
			options.size = parseNumber(*size, "--size");

			if(!(options.size > 0 && options.size <= MAX_SIZE)) throw UsageError("--size wants pixels per em in (0, 4096], not '" + *size + "'");
		} else if(const auto width = optionValue(args, i, "--width")) options.width = parseInteger(*width, "--width", 1, MAX_SIDE);
		else if(const auto color = optionValue(args, i, "--color")) options.color = parseColor(*color, "--color");
		else if(const auto background = optionValue(args, i, "--background")) options.background = parseColor(*background, "--background");
		else if(const auto features = optionValue(args, i, "--features")) options.features = *features;
		else if(const auto quality = optionValue(args, i, "--quality")) options.quality = parseQuality(*quality);
		else if(arg == "--svg") options.svg = true;
		else if(progressOption(arg, options.progress)) continue;
		else if(isOption(arg)) rejectOption(arg);
		else positional.push_back(arg);
	}

	expectPositional(positional, 3, 3, "<font> <string> <out.png|out.svg>");
	options.font = positional[0];
	options.text = positional[1];
	options.output = positional[2];

	try {
		(void)decodeUtf8(options.text);
	} catch(const std::invalid_argument& error) {
		throw UsageError(std::string("the string: ") + error.what());
	}

	return options;
}

// Pixels of a length in ems, rounded up, checked against MAX_SIDE.
uint32_t wholePixels(double pixels, const char* what) {
	const double whole = std::ceil(pixels);

	if(!(whole <= MAX_SIDE)) {
		std::ostringstream message;

		message << "the image would be " << std::fixed << std::setprecision(0) << whole << " pixels " << what << ", more than " << MAX_SIDE
				<< " (a smaller --size, or --width)";

		throw std::runtime_error(message.str());
	}

	return std::max(1u, static_cast<uint32_t>(whole));
}

// The color a layer paints in the SVG: its own, or its gradient's at the middle of its shape.
Color layerPaint(const Atlas& atlas, const Layer& layer, const Shape& shape) {
	if(!layer.gradientId) return layer.color;

	const double x = double(shape.bearingX) + 0.5 * double(shape.width);
	const double y = double(shape.bearingY) - 0.5 * double(shape.height);
	const Color premultiplied = render::sampleGradient(atlas, layer.gradientId, x, y);
	const slug_t a = premultiplied.a;

	if(a <= 0) return {0, 0, 0, 0};

	return {premultiplied.r / a, premultiplied.g / a, premultiplied.b / a, a * layer.color.a};
}

void writeSvg(const Atlas& atlas, const CompositeShape& composite, uint32_t width, uint32_t height, const TextOptions& options) {
	SvgDocument document(options.output, 0, 0, width, height, 1, "slughorn text: " + std::to_string(composite.size()) + " layers",
		options.background);

	for(const Layer& layer : composite.layers) {
		const Shape* shape = atlas.getShape(layer.key);

		if(!shape || shape->empty()) continue;

		const Color paint = layerPaint(atlas, layer, *shape);

		document.out() << "<path fill=\"" << hexColor(paint) << "\" fill-opacity=\"" << paint.a << "\" fill-rule=\""
					   << (shape->fillRule == FillRule::EvenOdd ? "evenodd" : "nonzero") << "\" d=\""
					   << pathData(shape->curves, layer.transform.x, layer.transform.y, layer.scale) << "\"/>\n";
	}

	document.close();
}

} // namespace

int runText(const std::vector<std::string>& args) {
	const TextOptions options = parseOptions(args);
	Progress progress(options.progress);
	const FontFace face(options.font);
	harfbuzz::Shaper shaper(face.get());

	try {
		shaper.setFeatures(options.features);
	} catch(const std::invalid_argument& error) {
		throw UsageError(std::string("--features: ") + error.what());
	}

	const FontMetrics metrics = freetype::readFontMetrics(face.get());
	text::LayoutOptions layoutOptions;

	layoutOptions.lineHeight = metrics.lineHeightRatio() > 0 ? double(metrics.lineHeightRatio()) : layoutOptions.lineHeight;
	if(options.width) layoutOptions.maximumWidth = *options.width / options.size;

	progress.stage("shaping and laying out the text");

	const text::Layout layout = text::layout(options.text, shaper, layoutOptions);
	const freetype::GlyphKeys keys(face.get());
	std::vector<freetype::IndexedGlyph> glyphs;
	std::size_t placed = 0;
	double advance = 0;

	for(const text::Line& line : layout.lines) {
		for(const text::PlacedGlyph& glyph : line.glyphs) glyphs.push_back({glyph.glyphIndex, keys.glyphKey(glyph.glyphIndex)});

		placed += line.glyphs.size();
		advance = std::max(advance, line.advance);
	}

	// Color layers where the font has them, outlines for the rest.
	Atlas atlas;
	const freetype::LoadConfig config = warningConfig();
	FT_Color* palette = nullptr;
	std::vector<freetype::IndexedGlyph> uncolored;

	if(FT_Palette_Select(face.get(), 0, &palette) != 0) palette = nullptr;

	freetype::loadColorGlyphIndices(face.get(), glyphs, palette, atlas, &uncolored, config);
	freetype::loadGlyphIndices(face.get(), uncolored, atlas, config);
	progress.stage("building the atlas of " + std::to_string(atlas.shapes().size()) + " shapes");
	atlas.build();

	// Pixel units, y up, the image's bottom left corner at the origin.
	const double size = options.size;
	const double margin = std::ceil(MARGIN_EMS * size);
	const double ascender = double(metrics.ascenderRatio) * size;
	const std::size_t lines = std::max<std::size_t>(1, layout.lines.size());
	const double linesHeight = double(metrics.ascenderRatio + metrics.descenderRatio) + double(lines - 1) * layoutOptions.lineHeight;
	const uint32_t width = wholePixels((options.width ? double(*options.width) : advance * size) + 2 * margin, "wide");
	const uint32_t height = wholePixels(linesHeight * size + 2 * margin, "high");
	const double originX = margin;
	const double originY = double(height) - margin - ascender;
	CompositeShape composite;

	for(const text::Line& line : layout.lines) {
		for(const text::PlacedGlyph& glyph : line.glyphs) {
			const Key key = keys.glyphKey(glyph.glyphIndex);
			const double x = originX + (glyph.x + glyph.xOffset) * size;
			const double y = originY + (glyph.y + glyph.yOffset) * size;

			if(const CompositeShape* colored = atlas.getComposite(key)) {
				for(Layer layer : colored->layers) {
					layer.transform = {cv(x + double(layer.transform.x) * size), cv(y + double(layer.transform.y) * size), 0};
					layer.scale = cv(double(layer.scale) * size);
					composite.layers.push_back(layer);
				}
			} else composite.layers.push_back({key, options.color, {cv(x), cv(y), 0}, cv(size)});
		}
	}

	if(options.svg) {
		progress.stage("writing " + options.output);
		writeSvg(atlas, composite, width, height, options);
	} else {
		progress.stage("rendering " + std::to_string(width) + " x " + std::to_string(height) + " pixels");

		const Surface image = colorSurface(render::renderComposite(atlas, composite, GridFrame{0, double(height), 1, width, height}, options.quality), options.background);

		progress.stage("writing " + options.output);
		writePng(image.get(), options.output);
	}

	std::cout << options.output << ": " << width << " x " << height << " px, " << size << " px/em, " << layout.lines.size()
			  << (layout.lines.size() == 1 ? " line, " : " lines, ") << placed << (placed == 1 ? " glyph\n" : " glyphs\n");

	return 0;
}

} // namespace slughorn::cli
