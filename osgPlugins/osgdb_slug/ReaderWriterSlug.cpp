// osgdb_slug: slughorn atlas files (.slug JSON, .slugb binary) as OpenSceneGraph scenes (and, by
// readImage, as the CPU renderer's picture of the same scene), and scenes holding an osgSlug atlas
// back into atlas files. Loaded by osgDB as osgdb_slug.so for
// .slug and as osgdb_slugb.so (a second name of the same file) for .slugb.
//
// A name "<font file>.slug" (or .slugb) for which no such file exists reads as the atlas of that
// font, and "<icon>.svg.slug" as the atlas of that SVG file, built as it is read: the
// pseudo-loader form of OSG's own .trans and .scale.
//
// The scene read: a MatrixTransform that stands the z = 0 plane up into the x-z plane (OSG's
// models are z-up, and osgviewer's home view looks along +y; upright=off leaves it out), over one
// Geode holding the atlas's StateSet and one osgSlug drawable per composite placed by
// SceneLayout. background= puts an osg::ClearNode on top: a loaded file cannot reach the
// viewer's camera, and a ClearNode is how a scene graph sets the clear color of the stage it is
// drawn in.

#include <algorithm>
#include <functional>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <osg/ClearNode>
#include <osg/Geode>
#include <osg/MatrixTransform>
#include <osg/Notify>
#include <osgDB/FileNameUtils>
#include <osgDB/FileUtils>
#include <osgDB/Registry>
#include <osgDB/fstream>
#include <osgSlug/GL3ShapeDrawable.hpp>
#include <osgSlug/Font.hpp>
#include <osgSlug/Notify.hpp>
#include <osgSlug/SSBOShapeDrawable.hpp>
#include <osgSlug/ShapeDrawable.hpp>
#include <slughorn/freetype.hpp>
#include <slughorn/serial.hpp>
#ifdef SLUGHORN_HAS_SVG
#include <slughorn/svg.hpp>
#endif

#include "AtlasPicture.hpp"
#include "PluginOptions.hpp"
#include "SceneLayout.hpp"

namespace osgSlugPlugin {

namespace {

std::string optionString(const osgDB::Options* options) {
	return options ? options->getOptionString() : std::string();
}

osg::ref_ptr<osgSlug::ShapeDrawable> makeDrawable(osgSlug::Atlas* atlas, const PlacedComposite& placed, DrawPath path) {
	osg::ref_ptr<osgSlug::ShapeDrawable> drawable;

	if(path == DrawPath::GL3) drawable = new osgSlug::GL3ShapeDrawable(atlas, placed.composite);
	else if(path == DrawPath::SSBO) drawable = new osgSlug::SSBOShapeDrawable(atlas, placed.composite);
	// The base class preferring SSBO is what decides per context (ShapeDrawable::DrawPath).
	else drawable = new osgSlug::ShapeDrawable(atlas, placed.composite, osgSlug::ShapeDrawable::SSBO);

	drawable->setName(placed.name);
	drawable->compile();

	return drawable;
}

osg::ref_ptr<osg::Node> buildScene(osgSlug::Atlas* atlas, const PluginOptions& options) {
	const std::vector<PlacedComposite> layout = layoutScene(*atlas, options);

	atlas->packTextures();

	osg::ref_ptr<osg::Geode> geode = new osg::Geode;

	geode->setName("slughorn atlas");
	geode->setStateSet(atlas->createDefaultStateSet());

	if(options.textMode) osgSlug::setTextMode(geode->getStateSet(), true);
	if(options.exact) osgSlug::setQualityMode(geode->getStateSet(), osgSlug::QualityMode::Exact);
	if(options.debugMode) osgSlug::setDebugMode(geode->getStateSet(), *options.debugMode);

	for(const PlacedComposite& placed : layout) geode->addDrawable(makeDrawable(atlas, placed, options.path));

	osg::ref_ptr<osg::Node> root = geode;

	if(options.upright) {
		osg::ref_ptr<osg::MatrixTransform> upright = new osg::MatrixTransform(osg::Matrix::rotate(osg::PI_2, osg::X_AXIS));

		upright->setName("slughorn atlas, x-z plane");
		upright->addChild(root);
		root = upright;
	}

	if(options.background) {
		const slughorn::Color& c = *options.background;
		osg::ref_ptr<osg::ClearNode> clear = new osg::ClearNode;

		clear->setName("slughorn atlas background");
		clear->setClearColor(osg::Vec4(c.r, c.g, c.b, c.a));
		clear->addChild(root);
		root = clear;
	}

	return root;
}

// One warning per read or write for the words that are not this plugin's options: the usual
// cause is a value with spaces that osgDB split (text=Hello, world shows "Hello," alone).
void warnAboutUnknownWords(const PluginOptions& options, const std::string& source) {
	if(options.unknownWords.empty()) return;

	std::string words;

	for(const std::string& word : options.unknownWords) words += (words.empty() ? "'" : " '") + word + "'";

	OSG_WARN << "osgdb_slug: '" << source << "': ignoring " << words << ": not an option of this plugin (a value with spaces wants quotes, "
		 << "text='a b' or text=\"a b\", or %20: text=a%20b)" << std::endl;
}

// The one osgSlug atlas every osgSlug drawable of a scene draws from.
class AtlasFinder: public osg::NodeVisitor {
public:
	AtlasFinder(): osg::NodeVisitor(TRAVERSE_ALL_CHILDREN) {}

	void apply(osg::Drawable& drawable) override {
		const auto* shapeDrawable = dynamic_cast<const osgSlug::ShapeDrawable*>(&drawable);
		const osgSlug::Atlas* atlas = shapeDrawable ? shapeDrawable->getAtlas() : nullptr;

		if(atlas && std::find(atlases.begin(), atlases.end(), atlas) == atlases.end()) atlases.push_back(atlas);
	}

	std::vector<const osgSlug::Atlas*> atlases;
};

// Throws std::invalid_argument when the scene holds no osgSlug atlas or more than one.
const osgSlug::Atlas& atlasOf(const osg::Node& node) {
	AtlasFinder finder;

	// NodeVisitors take non-const nodes; this one only reads.
	const_cast<osg::Node&>(node).accept(finder);

	if(finder.atlases.empty()) throw std::invalid_argument("the scene holds no osgSlug atlas (no osgSlug::ShapeDrawable with an atlas)");
	if(finder.atlases.size() > 1)
		throw std::invalid_argument("the scene holds " + std::to_string(finder.atlases.size()) + " osgSlug atlases; an atlas file holds one");

	return *finder.atlases.front();
}

// The atlas encoded in the format chosen; encoding first means a failure writes nothing.
std::string encode(const slughorn::Atlas& atlas, StreamFormat format) {
	std::ostringstream buffer;

	if(format == StreamFormat::JSON) slughorn::serial::writeJSON(atlas, buffer);
	else slughorn::serial::writeBinary(atlas, buffer);

	return std::move(buffer).str();
}

} // namespace

class ReaderWriterSlug: public osgDB::ReaderWriter {
public:
	ReaderWriterSlug() {
		supportsExtension("slug", "slughorn atlas (JSON, buffers in base64)");
		supportsExtension("slugb", "slughorn atlas (binary container)");
		supportsOption("composite=<key>", "Read: show only this composite, or this shape (U+XXXX, one character, or a name)");
		supportsOption("text=<utf8>", "Read: lay out this text from the atlas's glyphs; '...', \"...\" or %20 keep spaces, \\n starts a line (1.2 em down)");
		supportsOption("path=auto|ssbo|gl3", "Read: auto (the default) and ssbo draw through SSBO on GL 4.3 contexts, else GL3, per context; gl3: GL 3.3 everywhere");
		supportsOption("grid=<columns>", "Read: columns of the grid of composites or shapes (default: about as many as rows)");
		supportsOption("size=<units>", "Read: world units per em (default 1)");
		supportsOption("ppem=<pixels>", "readImage: pixels per em of the CPU renderer's picture (default 64)");
		supportsOption("color=<color>", "Read: multiplies every layer's color (glyphs are white): #rrggbb, #rrggbbaa or r,g,b[,a] in 0..1");
		supportsOption("background=<color>", "Read: clear color of the view (an osg::ClearNode over the scene), as color=");
		supportsOption("textmode=on|off", "Read: osgSlug text mode (2x2 samples per pixel; default off)");
		supportsOption("quality=rays|exact", "Read: osgSlug quality mode: rays (default) or exact (the area inside each pixel; readImage too)");
		supportsOption("debug=<0..6>", "Read: osgSlug debug mode: 1 bands, 2 band edges, 3 quad borders, 4 heatmap, 5 heatmap + edges, 6 quads (default 0, or OSGSLUG_DEBUG)");
		supportsOption("upright=on|off", "Read: stand the atlas plane up into the x-z plane (default on); off keeps it in x-y");
		supportsOption("format=slug|slugb", "Write to a stream: JSON (slug) or binary (slugb, the default)");
	}

	const char* className() const override { return "slughorn atlas reader/writer (osgSlug)"; }

	ReadResult readObject(const std::string& file, const Options* options) const override { return readNode(file, options); }
	ReadResult readObject(std::istream& in, const Options* options) const override { return readNode(in, options); }

	ReadResult readNode(const std::string& file, const Options* options) const override {
		return readNamed(file, options, &readScene);
	}

	ReadResult readNode(std::istream& in, const Options* options) const override {
		return readScene([&](PluginOptions&) { return slughorn::serial::read(in, "<stream>", osgSlug::notify); }, "<stream>", options);
	}

	ReadResult readImage(const std::string& file, const Options* options) const override {
		return readNamed(file, options, &readPicture);
	}

	ReadResult readImage(std::istream& in, const Options* options) const override {
		return readPicture([&](PluginOptions&) { return slughorn::serial::read(in, "<stream>", osgSlug::notify); }, "<stream>", options);
	}

	WriteResult writeObject(const osg::Object& object, const std::string& file, const Options* options) const override {
		const osg::Node* node = dynamic_cast<const osg::Node*>(&object);

		return node ? writeNode(*node, file, options) : WriteResult(WriteResult::FILE_NOT_HANDLED);
	}

	WriteResult writeObject(const osg::Object& object, std::ostream& out, const Options* options) const override {
		const osg::Node* node = dynamic_cast<const osg::Node*>(&object);

		return node ? writeNode(*node, out, options) : WriteResult(WriteResult::FILE_NOT_HANDLED);
	}

	WriteResult writeNode(const osg::Node& node, const std::string& file, const Options*) const override {
		const std::string extension = osgDB::getLowerCaseFileExtension(file);

		if(!acceptsExtension(extension)) return WriteResult::FILE_NOT_HANDLED;

		try {
			const std::string bytes = encode(atlasOf(node), extension == "slug" ? StreamFormat::JSON : StreamFormat::Binary);
			osgDB::ofstream out(file.c_str(), std::ios::binary | std::ios::trunc);

			out.write(bytes.data(), std::streamsize(bytes.size()));
			out.close();

			if(!out) return WriteResult("osgdb_slug: cannot write '" + file + "'");
		} catch(const std::exception& e) {
			return WriteResult("osgdb_slug: '" + file + "': " + e.what());
		}

		return WriteResult::FILE_SAVED;
	}

	WriteResult writeNode(const osg::Node& node, std::ostream& out, const Options* options) const override {
		try {
			const PluginOptions parsed = parseOptions(optionString(options));

			warnAboutUnknownWords(parsed, "<stream>");

			const std::string bytes = encode(atlasOf(node), parsed.streamFormat);

			out.write(bytes.data(), std::streamsize(bytes.size()));

			if(!out) return WriteResult("osgdb_slug: <stream>: cannot write");
		} catch(const std::exception& e) {
			return WriteResult("osgdb_slug: <stream>: " + std::string(e.what()));
		}

		return WriteResult::FILE_SAVED;
	}

private:
	// Reads the atlas; a pseudo-loader may choose what is shown when the options do not.
	using AtlasRead = std::function<slughorn::Atlas(PluginOptions&)>;
	using ReadAs = ReadResult (*)(const AtlasRead&, const std::string&, const Options*);

	// The atlas `file` names (atlasReader) read as `readAs` reads it.
	ReadResult readNamed(const std::string& file, const Options* options, ReadAs readAs) const {
		if(!acceptsExtension(osgDB::getLowerCaseFileExtension(file))) return ReadResult::FILE_NOT_HANDLED;

		std::string source;
		const AtlasRead read = atlasReader(file, options, source);

		return read ? readAs(read, source, options) : ReadResult(ReadResult::FILE_NOT_FOUND);
	}

	// What reads the atlas `file` names, and its name for messages: the atlas file on osgDB's data
	// path, or, as a pseudo-loader, for "<file>.slug" or ".slugb" with no such file, an atlas built
	// when read: of an SVG file (showing its composite unless composite= or text= says otherwise),
	// or of a font's printable ASCII (or the glyphs of text=), the font found as
	// osgSlug::readFontFile finds fonts. Empty when `file` is neither.
	static AtlasRead atlasReader(const std::string& file, const Options* options, std::string& source) {
		if(const std::string path = osgDB::findDataFile(file, options); !path.empty()) {
			source = path;
			return [path](PluginOptions&) { return slughorn::serial::read(path, osgSlug::notify); };
		}

		const std::string name = osgDB::getNameLessExtension(file);

		if(osgDB::getFileExtension(name).empty()) return {};

		source = file;

#ifdef SLUGHORN_HAS_SVG
		if(osgDB::getLowerCaseFileExtension(name) == "svg") {
			return [name, options, file](PluginOptions& parsed) {
				const std::string path = osgDB::findDataFile(name, options);

				if(path.empty()) throw std::runtime_error("neither an atlas file nor, as a pseudo-loader name, an SVG file '" + name + "' on the data path");

				slughorn::Atlas atlas;
				const slughorn::svg::ImportResult imported = slughorn::svg::importSvgFile(atlas, path);

				for(const std::string& warning : imported.warnings) OSG_WARN << "osgdb_slug: '" << file << "': " << warning << std::endl;

				if(!parsed.composite && !parsed.text) parsed.composite = imported.key;

				atlas.build();

				return atlas;
			};
		}
#endif

		return [name](PluginOptions& parsed) {
			const osg::ref_ptr<osgSlug::Font> font = osgSlug::readFontFile(name);

			if(!font) throw std::runtime_error("neither an atlas file nor, as a pseudo-loader name, a font file '" + name + "' (looked for as osgSlug::readFontFile looks)");

			slughorn::Atlas atlas;

			if(parsed.text) slughorn::freetype::loadFontGlyphs(font->path(), *parsed.text, atlas, font->loadConfig());
			else slughorn::freetype::loadAsciiFont(font->path(), atlas, font->loadConfig());

			atlas.build();

			return atlas;
		};
	}

	// Reads the atlas and makes what `make` makes of it; every failure becomes an error with a
	// message (serial::ReadError messages already name the file and the field).
	template<class Make>
	static ReadResult readAtlasAs(const AtlasRead& read, const std::string& source, const Options* options, Make make) {
		try {
			PluginOptions parsed = parseOptions(optionString(options));

			warnAboutUnknownWords(parsed, source);

			slughorn::Atlas atlas = read(parsed);

			return ReadResult(make(std::move(atlas), parsed).get());
		} catch(const slughorn::serial::ReadError& e) {
			return ReadResult(std::string(e.what()));
		} catch(const std::exception& e) {
			return ReadResult("osgdb_slug: '" + source + "': " + e.what());
		}
	}

	static ReadResult readScene(const AtlasRead& read, const std::string& source, const Options* options) {
		return readAtlasAs(read, source, options, [](slughorn::Atlas&& atlas, const PluginOptions& parsed) {
			osg::ref_ptr<osgSlug::Atlas> gpuAtlas = new osgSlug::Atlas(std::move(atlas));

			return buildScene(gpuAtlas.get(), parsed);
		});
	}

	static ReadResult readPicture(const AtlasRead& read, const std::string& source, const Options* options) {
		return readAtlasAs(read, source, options, [](slughorn::Atlas&& atlas, const PluginOptions& parsed) { return atlasPicture(atlas, parsed); });
	}
};

} // namespace osgSlugPlugin

// The macro pastes the class name into identifiers: it wants it unqualified.
using osgSlugPlugin::ReaderWriterSlug;

REGISTER_OSGPLUGIN(slug, ReaderWriterSlug)
