// Fonts by name: readFontFile finds a font as osgText does, opens each file once, and a Text
// without a font draws with the default one.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <osgDB/Registry>
#include <osgSlug/Text.hpp>
#include <slughorn/composite_render.hpp>

#include "gl_harness.hpp"

namespace {

using namespace osgSlug::test;

// What osg::notify says while `f` runs.
template<typename F>
std::string noticesOf(F&& f) {
	osg::ref_ptr<NoticeLog> log = new NoticeLog;
	osg::ref_ptr<osg::NotifyHandler> previous = osg::getNotifyHandler();

	osg::setNotifyHandler(log.get());
	f();
	osg::setNotifyHandler(previous.get());

	return log->text();
}

TEST(FontCache, OneFontPerFileAndFace) {
	osg::ref_ptr<osgSlug::Font> byName = osgSlug::readFontFile("DejaVuSans.ttf");
	osg::ref_ptr<osgSlug::Font> byPath = osgSlug::readFontFile(SLUGHORN_DATA_DIR "/DejaVuSans.ttf");
	osg::ref_ptr<osgSlug::Font> mono = osgSlug::readFontFile("DejaVuSansMono.ttf");

	ASSERT_TRUE(byName && mono);
	EXPECT_EQ(byName, byPath);
	EXPECT_NE(byName, mono);
	EXPECT_NE(byName->getAtlas(), mono->getAtlas());
	EXPECT_TRUE(byName->getAtlas()->isPacked());
	EXPECT_EQ(osgSlug::getDefaultFont(), byName.get());
}

TEST(FontCache, FontsOnTheDataFilePathAreFound) {
	const std::filesystem::path folder = std::filesystem::temp_directory_path() / "osgSlug_font_path";

	std::filesystem::create_directories(folder);
	std::filesystem::copy_file(SLUGHORN_DATA_DIR "/DejaVuSansMono.ttf", folder / "OnThePath.ttf", std::filesystem::copy_options::overwrite_existing);

	EXPECT_EQ(osgSlug::readFontFile("OnThePath.ttf"), nullptr);
	osgDB::Registry::instance()->getDataFilePathList().push_back(folder.string());

	osg::ref_ptr<osgSlug::Font> found = osgSlug::readFontFile("OnThePath.ttf");

	osgDB::Registry::instance()->getDataFilePathList().pop_back();
	ASSERT_TRUE(found);
	EXPECT_NE(found->path().find("OnThePath.ttf"), std::string::npos);

	// A name found is not searched for again: off the path now, it still gives its font.
	EXPECT_EQ(osgSlug::readFontFile("OnThePath.ttf"), found);
}

TEST(FontCache, MissingFontsAreNamed) {
	osg::ref_ptr<osgSlug::Font> missing;
	const std::string said = noticesOf([&] { missing = osgSlug::readFontFile("NoSuchFont.ttf"); });

	EXPECT_EQ(missing, nullptr);
	EXPECT_NE(said.find("osgSlug::readFontFile: no font 'NoSuchFont.ttf'"), std::string::npos) << said;

	// A file that is not a font.
	const std::filesystem::path notAFont = std::filesystem::temp_directory_path() / "osgSlug_not_a_font.ttf";

	std::ofstream(notAFont) << "not a font";

	const std::string broken = noticesOf([&] { missing = osgSlug::readFontFile(notAFont.string()); });

	EXPECT_EQ(missing, nullptr);
	EXPECT_NE(broken.find("cannot open font"), std::string::npos) << broken;
}

// A Text without a font, and one whose font is not found, draw with the default font.
TEST(FontCache, TextsDrawWithTheDefaultFont) {
	const slughorn::GridFrame frame{-2.13, 30.37, 1, 96, 40};
	osg::ref_ptr<osgSlug::Text> unset = new osgSlug::Text;
	osg::ref_ptr<osgSlug::Text> unknown = new osgSlug::Text;

	unset->setCharacterSize(24);
	unset->setText("Ok?");

	const std::string said = noticesOf([&] { unknown->setFont("NoSuchFont.ttf"); });

	EXPECT_NE(said.find("osgSlug::Text::setFont: 'NoSuchFont.ttf' not found; the Text draws with the default font"), std::string::npos) << said;
	unknown->setCharacterSize(24);
	unknown->setText("Ok?");

	for(osgSlug::Text* text : {unset.get(), unknown.get()}) {
		EXPECT_EQ(text->getFont(), nullptr);
		ASSERT_EQ(text->getActiveFont(), osgSlug::getDefaultFont());
		ASSERT_EQ(text->getComposite().layers.size(), 3u);

		osg::ref_ptr<osg::Image> image = render(geodeOf(text).get(), View::ortho(frame));
		const slughorn::render::ColorGrid expected = slughorn::render::renderComposite(*text->getAtlas(), text->getComposite(), frame);

		EXPECT_LE(worstChannelDifference(*image, expected), 3);
	}

	// Named, it shares the cached font's atlas.
	osg::ref_ptr<osgSlug::Text> named = new osgSlug::Text;

	named->setFont("DejaVuSans.ttf");
	named->setText("Ok?");
	EXPECT_EQ(named->getFont(), osgSlug::getDefaultFont());
	EXPECT_EQ(named->getAtlas(), unset->getAtlas());
}

} // namespace
