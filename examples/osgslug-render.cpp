// Renders one shape or composite of a .slug/.slugb atlas headless into a PNG.
//
//   osgslug-render <atlas> <key> --out x.png [--size N] [--gl3] [--debug M] [--angle deg] [--perspective]
//
// A key is U+XXXX, a single UTF-8 character, or a name (the slughorn CLI's rule).

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include <osg/Geode>
#include <osgSlug/GL3ShapeDrawable.hpp>
#include <osgSlug/SSBOShapeDrawable.hpp>
#include <slughorn/key_text.hpp>
#include <slughorn/serial.hpp>

#include "headless_view.hpp"

namespace {

int usage(const char* why) {
	if(why) std::fprintf(stderr, "osgslug-render: %s\n", why);

	std::fprintf(stderr, "usage: osgslug-render <atlas.slug|.slugb> <key> --out x.png [--size N] [--gl3] [--debug M] [--angle deg] [--perspective]\n");

	return 2;
}

// A whole-number argument in [lo, hi], or nothing.
bool parseInt(const char* text, long lo, long hi, long& value) {
	char* end = nullptr;

	value = std::strtol(text, &end, 10);

	return end != text && *end == '\0' && value >= lo && value <= hi;
}

} // namespace

int main(int argc, char** argv) {
	std::string atlasPath;
	std::string keyText;
	std::string out;
	example::ViewOptions view;
	bool gl3 = false;
	long debug = 0;

	for(int i = 1; i < argc; i++) {
		const std::string arg = argv[i];
		const bool hasValue = i + 1 < argc;
		long value = 0;

		if(arg == "--help" || arg == "-h") return usage(nullptr);
		else if(arg == "--gl3") gl3 = true;
		else if(arg == "--perspective") view.perspective = true;
		else if(arg == "--out" && hasValue) out = argv[++i];
		else if(arg == "--size" && hasValue) {
			if(!parseInt(argv[++i], 1, 8192, value)) return usage("--size wants a pixel count 1..8192");
			view.width = view.height = int(value);
		}
		else if(arg == "--debug" && hasValue) {
			if(!parseInt(argv[++i], 0, 6, debug)) return usage("--debug wants a mode 0..6");
		}
		else if(arg == "--angle" && hasValue) {
			char* end = nullptr;
			view.angleDegrees = std::strtod(argv[++i], &end);
			if(*end != '\0') return usage("--angle wants degrees");
		}
		else if(arg.starts_with("--")) return usage(("unknown or incomplete option " + arg).c_str());
		else if(atlasPath.empty()) atlasPath = arg;
		else if(keyText.empty()) keyText = arg;
		else return usage(("unexpected argument " + arg).c_str());
	}

	if(atlasPath.empty() || keyText.empty() || out.empty()) return usage("an atlas, a key and --out are required");

	try {
		osg::ref_ptr<osgSlug::Atlas> atlas = new osgSlug::Atlas(slughorn::serial::read(atlasPath));

		atlas->packTextures();

		const slughorn::Key key = slughorn::parseKeyText(keyText);
		osg::ref_ptr<osgSlug::ShapeDrawable> drawable;
		const slughorn::CompositeShape composite = osgSlug::ShapeDrawable::compositeFor(*atlas, key);

		if(gl3) drawable = new osgSlug::GL3ShapeDrawable(atlas.get(), composite);
		else drawable = new osgSlug::SSBOShapeDrawable(atlas.get(), composite);

		drawable->compile();

		osg::StateSet* stateSet = drawable->getOrCreateStateSet();

		stateSet->merge(*atlas->createDefaultStateSet());

		if(debug != 0) osgSlug::setDebugMode(stateSet, int(debug));

		osg::ref_ptr<osg::Geode> geode = new osg::Geode;

		geode->addDrawable(drawable.get());
		example::renderToPNG(geode.get(), view, out);
		std::printf("wrote %s (%dx%d, %s path, %zu layers)\n", out.c_str(), view.width, view.height, gl3 ? "GL3" : "SSBO", composite.layers.size());
	} catch(const std::exception& e) {
		std::fprintf(stderr, "osgslug-render: %s\n", e.what());

		return 1;
	}

	return 0;
}
