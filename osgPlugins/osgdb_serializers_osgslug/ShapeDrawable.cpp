// osgSlug's shape drawables in scene files: what a drawable is made from (its atlas, shared;
// its layers as they are now, runtime changes included; its drawing path) and whether it was
// compiled. Its vertex arrays and layer buffers are rebuilt by compile() on read, so the
// osg::Geometry wrapper's fields are not written; the StateSet is (its program is replaced by the
// library's own when the drawable compiles).

#include <exception>
#include <string>

#include <osg/Notify>
#include <osgDB/InputStream>
#include <osgDB/ObjectWrapper>
#include <osgDB/OutputStream>
#include <osgDB/Serializer>
#include <osgSlug/GL3ShapeDrawable.hpp>
#include <osgSlug/SSBOShapeDrawable.hpp>

#include "ShapeDrawableFields.hpp"
#include "StreamValues.hpp"

namespace {

bool checkAtlas(const osgSlug::ShapeDrawable& drawable) {
	return drawable.getAtlas() != nullptr;
}

bool writeAtlas(osgDB::OutputStream& os, const osgSlug::ShapeDrawable& drawable) {
	os.writeObject(drawable.getAtlas());

	return true;
}

bool readAtlas(osgDB::InputStream& is, osgSlug::ShapeDrawable& drawable) {
	const osg::ref_ptr<osgSlug::Atlas> atlas = is.readObjectOfType<osgSlug::Atlas>();

	drawable.setAtlas(atlas.get());

	return !is.getException();
}

bool checkComposite(const osgSlug::ShapeDrawable&) {
	return true;
}

bool writeComposite(osgDB::OutputStream& os, const osgSlug::ShapeDrawable& drawable) {
	osgSlug::serializers::write(os, drawable.getComposite());

	return true;
}

bool readComposite(osgDB::InputStream& is, osgSlug::ShapeDrawable& drawable) {
	drawable.setComposite(osgSlug::serializers::readComposite(is));

	return !is.getException();
}

bool checkCompiled(const osgSlug::ShapeDrawable&) {
	return true;
}

bool writeCompiled(osgDB::OutputStream& os, const osgSlug::ShapeDrawable& drawable) {
	os << drawable.isCompiled() << std::endl;

	return true;
}

// A drawable saved compiled compiles again as soon as it is read (its atlas was packed when read).
bool readCompiled(osgDB::InputStream& is, osgSlug::ShapeDrawable& drawable) {
	bool compiled = false;

	is >> compiled;

	if(is.getException() || !compiled) return !is.getException();

	if(!drawable.getAtlas()) {
		OSG_WARN << drawable.className() << " '" << drawable.getName() << "' in a scene file: saved compiled but without an atlas; it draws nothing" << std::endl;
		return true;
	}

	try {
		drawable.compile();
	} catch(const std::exception& error) {
		is.throwException(std::string(drawable.className()) + " '" + drawable.getName() + "' in a scene file: " + error.what());
		return false;
	}

	return true;
}

} // namespace

void osgSlug::serializers::addShapeDrawableFields(osgDB::ObjectWrapper* wrapper, const std::function<void(osgDB::ObjectWrapper*)>& extra) {
	using osgSlug::ShapeDrawable;
	using Fields = osgDB::UserSerializer<ShapeDrawable>;
	using DrawPathField = osgDB::EnumSerializer<ShapeDrawable, ShapeDrawable::DrawPath, void>;

	wrapper->addSerializer(new Fields("Atlas", &checkAtlas, &readAtlas, &writeAtlas), osgDB::BaseSerializer::RW_USER);
	wrapper->addSerializer(new Fields("Composite", &::checkComposite, &::readComposite, &::writeComposite), osgDB::BaseSerializer::RW_USER);

	osg::ref_ptr<DrawPathField> drawPath = new DrawPathField("DrawPath", ShapeDrawable::SSBO, &ShapeDrawable::getDrawPath, &ShapeDrawable::setDrawPath);

	drawPath->add("SSBO", ShapeDrawable::SSBO);
	drawPath->add("GL3", ShapeDrawable::GL3);
	wrapper->addSerializer(drawPath.get(), osgDB::BaseSerializer::RW_ENUM);

	if(extra) extra(wrapper);

	wrapper->addSerializer(new Fields("Compiled", &checkCompiled, &readCompiled, &writeCompiled), osgDB::BaseSerializer::RW_USER);
}

REGISTER_OBJECT_WRAPPER(osgSlug_ShapeDrawable, new osgSlug::ShapeDrawable, osgSlug::ShapeDrawable,
	"osg::Object osg::Node osg::Drawable osgSlug::ShapeDrawable") {
	osgSlug::serializers::addShapeDrawableFields(wrapper);
}

// Each wrapper in a namespace of its own: the macro declares MyClass where it stands.
namespace ssbo {
REGISTER_OBJECT_WRAPPER(osgSlug_SSBOShapeDrawable, new osgSlug::SSBOShapeDrawable, osgSlug::SSBOShapeDrawable,
	"osg::Object osg::Node osg::Drawable osgSlug::ShapeDrawable osgSlug::SSBOShapeDrawable") {
	(void)wrapper;
}
} // namespace ssbo

namespace gl3 {
REGISTER_OBJECT_WRAPPER(osgSlug_GL3ShapeDrawable, new osgSlug::GL3ShapeDrawable, osgSlug::GL3ShapeDrawable,
	"osg::Object osg::Node osg::Drawable osgSlug::ShapeDrawable osgSlug::GL3ShapeDrawable") {
	(void)wrapper;
}
} // namespace gl3
