// libFuzzer harness for the osgdb_slug plugin's readNode on a stream (what osgDB hands it for a
// .slug or .slugb stream: serial::read tells the two forms apart by their bytes, the extension
// only picks the plugin). The plugin's code is linked in; osgDB's Registry finds it for both
// extensions. Each input is read twice, as the default grid of composites or shapes and as a
// text laid out from the atlas's glyphs on the GL3 path: every read either returns a scene with
// finite bounds or fails with a message; a crash, leak, hang or any other result is a finding.
// No GL context is needed: readNode builds a scene graph only. Build and run: ./build.sh fuzz
// [seconds]; seeds: tests/fuzz/corpus and data/slughorn1 (the atlas reader's).

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>

#include <osg/Notify>
#include <osgDB/Options>
#include <osgDB/Registry>

namespace {

osgDB::ReaderWriter* plugin = nullptr;

void readAndCheck(const std::string& bytes, const char* optionString) {
	std::istringstream in(bytes);
	osg::ref_ptr<osgDB::Options> options = new osgDB::Options(optionString);
	// Not const: ReadResult's getters are not.
	osgDB::ReaderWriter::ReadResult result = plugin->readNode(in, options.get());

	if(result.success()) {
		const osg::Node* node = result.getNode();

		// What the plugin accepts is a scene with a finite bounding sphere (culling needs one).
		if(!node || !std::isfinite(node->getBound().radius()) || node->getBound().center().isNaN()) std::abort();
	} else if(result.status() != osgDB::ReaderWriter::ReadResult::ERROR_IN_READING_FILE || result.message().empty()) {
		std::abort();
	}
}

} // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
	// The plugin warns (osg::notify) about what it skips; formatting that for every input only slows the search.
	osg::setNotifyLevel(osg::FATAL);

	osgDB::Registry& registry = *osgDB::Registry::instance();

	plugin = registry.getReaderWriterForExtension("slug");

	// The linked-in plugin for both extensions, not one osgDB loaded from disk.
	if(!plugin || std::string(plugin->className()) != "slughorn atlas reader/writer (osgSlug)" || registry.getReaderWriterForExtension("slugb") != plugin)
		std::abort();

	return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
	const std::string bytes(reinterpret_cast<const char*>(data), size);

	readAndCheck(bytes, "");
	readAndCheck(bytes, "text='Slug Ag\\n01' path=gl3 upright=off");

	return 0;
}
