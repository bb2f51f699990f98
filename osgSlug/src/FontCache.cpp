// readFontFile() and getDefaultFont(): fonts by name, one Font per file and face.

#include <cstdlib>
#include <filesystem>
#include <map>
#include <mutex>
#include <stdexcept>
#include <utility>

#include <osg/Notify>
#include <osgDB/FileUtils>

#include "osgSlug/Font.hpp"

namespace osgSlug {

namespace {

// Where the fonts shipped with osgSlug are: installed, then the source tree's data folder (for
// programs run from the build tree). Compile definitions from osgSlug/CMakeLists.txt.
const char* const SHIPPED_FONT_FOLDERS[] = {OSGSLUG_INSTALLED_FONT_DIR, OSGSLUG_SOURCE_FONT_DIR};

constexpr const char* DEFAULT_FONT = "DejaVuSans.ttf";

// System font folders, searched through their subfolders (Debian's are fonts-*/ packages).
const char* const SYSTEM_FONT_FOLDERS[] = {"/usr/share/fonts", "/usr/local/share/fonts"};

// The file named `name` under `folder` and its subfolders, or "".
std::string findBelow(const std::filesystem::path& folder, const std::string& name) {
	std::error_code error;

	for(std::filesystem::recursive_directory_iterator it(folder, std::filesystem::directory_options::skip_permission_denied, error), end;
		!error && it != end; it.increment(error)) {
		if(it->path().filename() == name && it->is_regular_file(error)) return it->path().string();
	}

	return {};
}

// The file `name` names (see readFontFile), or "" when there is none. (osgText::findFontFile
// answers every name with some font, so it cannot say that one is missing.)
std::string findFont(const std::string& name) {
	std::error_code error;

	if(std::filesystem::is_regular_file(name, error)) return name;

	for(const std::string& candidate : {name, "fonts/" + name}) {
		if(std::string found = osgDB::findDataFile(candidate); !found.empty()) return found;
	}

	for(const char* folder : SHIPPED_FONT_FOLDERS) {
		const std::filesystem::path path = std::filesystem::path(folder) / name;

		if(std::filesystem::is_regular_file(path, error)) return path.string();
	}

	for(const char* folder : SYSTEM_FONT_FOLDERS) {
		if(std::string found = findBelow(folder, name); !found.empty()) return found;
	}

	if(const char* home = std::getenv("HOME")) return findBelow(std::filesystem::path(home) / ".fonts", name);

	return {};
}

} // namespace

osg::ref_ptr<Font> readFontFile(const std::string& name, unsigned int faceIndex) {
	using FontKey = std::pair<std::string, unsigned int>;
	static std::mutex mutex;
	// By file (canonical path) and face; and by the name asked for, so a name found once is not
	// searched for again (the system folders are walked through their subfolders).
	static std::map<FontKey, osg::ref_ptr<Font>> fonts;
	static std::map<FontKey, osg::ref_ptr<Font>> byName;

	{
		std::lock_guard<std::mutex> lock(mutex);

		if(const auto it = byName.find({name, faceIndex}); it != byName.end()) return it->second;
	}

	const std::string path = findFont(name);

	if(path.empty()) {
		OSG_WARN << "osgSlug::readFontFile: no font '" << name << "' as a path, on the data file path (OSGFILEPATH), among osgSlug's fonts ("
				 << OSGSLUG_INSTALLED_FONT_DIR << ") or the system font folders" << std::endl;

		return nullptr;
	}

	std::error_code error;
	const std::filesystem::path canonical = std::filesystem::weakly_canonical(path, error);
	const FontKey key{error ? path : canonical.string(), faceIndex};
	std::lock_guard<std::mutex> lock(mutex);

	if(const auto it = fonts.find(key); it != fonts.end()) return byName[{name, faceIndex}] = it->second;

	try {
		osg::ref_ptr<Atlas> atlas = new Atlas;
		osg::ref_ptr<Font> font = new Font(key.first, atlas.get(), 0, faceIndex);

		atlas->packTextures();
		fonts.emplace(key, font);
		byName.emplace(FontKey{name, faceIndex}, font);

		return font;
	} catch(const std::exception& e) {
		OSG_WARN << "osgSlug::readFontFile: '" << name << "': " << e.what() << std::endl;

		return nullptr;
	}
}

Font* getDefaultFont() {
	static const osg::ref_ptr<Font> font = readFontFile(DEFAULT_FONT);

	return font.get();
}

} // namespace osgSlug
