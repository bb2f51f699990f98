// osgSlug::Atlas in scene files: the atlas' own file written inside the scene, as .slug JSON in
// text scenes (.osgt, .osgx) and .slugb bytes in binary ones (.osgb), so that it carries the
// atlas format's version and reads back through slughorn::serial::read, which reads every
// version it knows. Drawables and textures refer to the one atlas object (osgDB writes a shared
// object once).

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <span>
#include <sstream>
#include <string>

#include <osgDB/InputStream>
#include <osgDB/ObjectWrapper>
#include <osgDB/OutputStream>
#include <osgDB/Serializer>
#include <osgSlug/Atlas.hpp>
#include <osgSlug/Notify.hpp>
#include <slughorn/serial.hpp>

namespace {

// A binary scene holds the atlas file in chunks of at most this many bytes, each after its size
// and the last followed by 0, so that a reader allocates no more than the stream holds.
constexpr std::size_t CHUNK_BYTES = std::size_t(1) << 20;

bool checkData(const osgSlug::Atlas&) {
	return true;
}

bool writeData(osgDB::OutputStream& os, const osgSlug::Atlas& atlas) {
	std::ostringstream file;

	if(os.isBinary()) slughorn::serial::writeBinary(atlas, file);
	else slughorn::serial::writeJSON(atlas, file);

	const std::string bytes = file.str();

	if(os.isBinary()) {
		for(std::size_t at = 0; at < bytes.size(); at += CHUNK_BYTES) {
			const auto size = static_cast<unsigned int>(std::min(CHUNK_BYTES, bytes.size() - at));

			os << size;
			os.writeCharArray(bytes.data() + at, size);
		}

		os << 0u;
	}

	else os.writeWrappedString(bytes);

	os << std::endl;

	return true;
}

// Reads the atlas and packs it (its drawables compile as they are read); a file the atlas
// reader refuses makes the stream fail with the reader's message.
bool readData(osgDB::InputStream& is, osgSlug::Atlas& atlas) {
	std::string bytes;

	if(is.isBinary()) {
		for(;;) {
			unsigned int size = 0;

			// Also where a short chunk before it shows as a failed stream.
			is >> size;

			if(is.getException() || size == 0) break;

			if(size > CHUNK_BYTES) {
				is.throwException("osgSlug::Atlas: a chunk of the atlas file is " + std::to_string(size) + " bytes, more than " + std::to_string(CHUNK_BYTES));
				return false;
			}

			const std::size_t at = bytes.size();

			bytes.resize(at + size);
			is.readCharArray(bytes.data() + at, size);
		}
	}

	else is.readWrappedString(bytes);

	if(is.getException()) return false;

	try {
		static_cast<slughorn::Atlas&>(atlas) = slughorn::serial::read(std::span<const uint8_t>(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size()),
			"osgSlug::Atlas '" + atlas.getName() + "' in a scene file", osgSlug::notify);
		atlas.packTextures();
	} catch(const std::exception& error) {
		is.throwException(error.what());
		return false;
	}

	return true;
}

} // namespace

REGISTER_OBJECT_WRAPPER(osgSlug_Atlas, new osgSlug::Atlas, osgSlug::Atlas, "osg::Object osgSlug::Atlas") {
	ADD_USER_SERIALIZER(Data);
}
