// An osgSlug atlas texture in scene files: which atlas (written once, shared) and which of its
// textures. Its GL parameters are the atlas texture's own, set again on read, and its texels
// come from the atlas, so the osg::Texture wrappers' fields are not written.

#include <string>

#include <osgDB/InputStream>
#include <osgDB/ObjectWrapper>
#include <osgDB/OutputStream>
#include <osgDB/Serializer>

#include "AtlasTexture.hpp"
#include "osgSlug/Atlas.hpp"

namespace {

using Source = osgSlug::AtlasTexture::Source;

const char* sourceName(Source source) {
	switch(source) {
	case Source::Curves: return "CURVES";
	case Source::Bands: return "BANDS";
	case Source::Gradients: return "GRADIENTS";
	}

	return "";
}

bool checkSource(const osgSlug::AtlasTexture& texture) {
	return texture.getAtlas() != nullptr;
}

bool writeSource(osgDB::OutputStream& os, const osgSlug::AtlasTexture& texture) {
	os << std::string(sourceName(texture.getSource()));
	os.writeObject(texture.getAtlas());

	return true;
}

bool readSource(osgDB::InputStream& is, osgSlug::AtlasTexture& texture) {
	std::string name;

	is >> name;

	const osg::ref_ptr<osgSlug::Atlas> atlas = is.readObjectOfType<osgSlug::Atlas>();

	if(is.getException()) return false;

	for(const Source source : {Source::Curves, Source::Bands, Source::Gradients}) {
		if(name != sourceName(source)) continue;

		if(!atlas) {
			is.throwException("osgSlug::AtlasTexture: the " + name + " texture has no atlas");
			return false;
		}

		texture.setSource(*atlas, source);

		return true;
	}

	is.throwException("osgSlug::AtlasTexture: '" + name + "' is not CURVES, BANDS or GRADIENTS");

	return false;
}

} // namespace

REGISTER_OBJECT_WRAPPER(osgSlug_AtlasTexture, new osgSlug::AtlasTexture, osgSlug::AtlasTexture, "osg::Object osg::StateAttribute osgSlug::AtlasTexture") {
	ADD_USER_SERIALIZER(Source);
}
