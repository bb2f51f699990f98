#include "info_command.hpp"

#include <iostream>
#include <stdexcept>

#include "arguments.hpp"
#include "atlas_source.hpp"
#include "key_argument.hpp"
#include "slughorn/serial.hpp"
#include "usage_error.hpp"

namespace slughorn::cli {

namespace {

const char* formatName(Atlas::TextureFormat format) {
	switch(format) {
	case Atlas::TextureFormat::RGBA32F: return "RGBA32F";
	case Atlas::TextureFormat::RGBA16UI: return "RGBA16UI";
	case Atlas::TextureFormat::RGBA8: return "RGBA8";
	}

	return "?";
}

void printTexture(const char* name, const Atlas::TextureData& t) {
	std::cout << "  " << name << ": " << t.width << " x " << t.height << " " << formatName(t.format) << ", " << t.bytes.size() << " bytes\n";
}

void printSummary(const Atlas& atlas, const std::string& path) {
	const Atlas::PackingStats& s = atlas.getPackingStats();

	std::cout << path << "\n"
			  << "shapes: " << atlas.shapes().size() << " (" << s.emptyShapes << " empty)\n"
			  << "composites: " << atlas.compositeKeys().size() << "\n"
			  << "gradients: " << atlas.gradients().size() << "\n"
			  << "textures (width " << atlas.width() << "):\n";
	printTexture("curve", atlas.getCurveTextureData());
	printTexture("band", atlas.getBandTextureData());
	printTexture("gradient", atlas.getGradientTextureData());
	std::cout << "packing:\n"
			  << "  curves " << s.curves << ", contour runs " << s.contourRuns << ", curve texels " << s.curveTexels << "\n"
			  << "  bands " << s.bands << ", indirection tables " << s.indirectionTables << ", header texels " << s.bandHeaderTexels << "\n"
			  << "  list entries " << s.bandListEntries << ", shared lists " << s.sharedBandLists << ", axis-parallel dropped "
			  << s.axisParallelDropped << ", band texels " << s.bandTexels << "\n"
			  << "  texture width " << s.textureWidth << ", curve rows " << s.curveTextureHeight << ", band rows " << s.bandTextureHeight << "\n";
}

void printSplits(const char* axis, const std::vector<slug_t>& splits) {
	std::cout << "  splits " << axis << ":";

	for(slug_t s : splits) std::cout << " " << s;

	std::cout << (splits.empty() ? " none\n" : "\n");
}

void printShape(const Shape& s) {
	std::cout << "shape " << s.key.str() << " (index " << s.index << ")\n"
			  << "  bearing " << s.bearingX << ", " << s.bearingY << "  size " << s.width << " x " << s.height << "  advance " << s.advance << "\n"
			  << "  origin " << s.originX << ", " << s.originY << "  fill " << (s.fillRule == FillRule::EvenOdd ? "evenodd" : "nonzero") << "\n"
			  << "  curves " << s.curves.size() << (s.empty() ? " (empty)" : "") << "\n"
			  << "  local frame " << s.frameX << ", " << s.frameY << " size " << s.frameSize << "\n"
			  << "  curve texel " << s.curveTexX << ", " << s.curveTexY << "  band block " << s.bandTexX << ", " << s.bandTexY << "\n"
			  << "  bands x: max " << s.bandMaxX << (s.bandIndirectX ? " (indirect)" : "") << ", scale " << s.bandScaleX << ", offset " << s.bandOffsetX << "\n"
			  << "  bands y: max " << s.bandMaxY << (s.bandIndirectY ? " (indirect)" : "") << ", scale " << s.bandScaleY << ", offset " << s.bandOffsetY << "\n";
	printSplits("x", s.splitsX);
	printSplits("y", s.splitsY);
}

void printComposite(const Key& key, const CompositeShape& c) {
	std::cout << "composite " << key.str() << ": " << c.size() << " layers, advance " << c.advance << "\n";

	for(std::size_t i = 0; i < c.size(); i++) {
		const Layer& l = c[i];

		std::cout << "  [" << i << "] " << l.key.str() << " color " << l.color.r << " " << l.color.g << " " << l.color.b << " " << l.color.a
				  << " at " << l.transform.x << ", " << l.transform.y << ", " << l.transform.z << " scale " << l.scale << " effect " << l.effectId
				  << " (" << l.effectParam << ") gradient " << l.gradientId << " expand " << l.expand << (l.visible ? "" : " hidden") << "\n";
	}
}

} // namespace

int runInfo(const std::vector<std::string>& args) {
	for(const std::string& arg : args)
		if(isOption(arg)) rejectOption(arg);

	expectPositional(args, 1, 2, "<atlas> [key]");

	const Atlas atlas = serial::read(args[0]);

	if(args.size() == 1) {
		printSummary(atlas, args[0]);
		return 0;
	}

	const Key key = parseKeyArgument(args[1]);
	const Shape* shape = atlas.getShape(key);
	const CompositeShape* composite = atlas.getComposite(key);

	if(!shape && !composite) throw std::runtime_error("'" + args[0] + "' has no shape or composite " + key.str());
	if(shape) printShape(*shape);
	if(composite) printComposite(key, *composite);

	return 0;
}

} // namespace slughorn::cli
