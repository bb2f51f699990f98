#pragma once

// DejaVu Sans ASCII for the GL tests: in an atlas of its own, loaded, built and packed.

#include <string>

#include <osgSlug/Font.hpp>

namespace osgSlug::test {

inline const std::string SANS = SLUGHORN_DATA_DIR "/DejaVuSans.ttf";

// A new one (for tests that count or grow what its atlas holds).
inline osg::ref_ptr<osgSlug::Font> packedSans() {
	osg::ref_ptr<osgSlug::Atlas> atlas = new osgSlug::Atlas(512);
	osg::ref_ptr<osgSlug::Font> font = new osgSlug::Font(SANS, atlas.get());

	font->load();
	atlas->build();
	atlas->packTextures();

	return font;
}

// One for the whole test program, for tests that only read it.
inline osgSlug::Font* sharedSans() {
	static osg::ref_ptr<osgSlug::Font> font = packedSans();

	return font.get();
}

} // namespace osgSlug::test
