#pragma once

// Compiling a drawable as its scene file is read: a failure (a gradient the atlas lacks, say)
// fails the read with a message naming the drawable.

#include <exception>
#include <string>

#include <osgDB/InputStream>
#include <osgSlug/ShapeDrawable.hpp>

namespace osgSlug::serializers {

inline bool compileOnRead(osgDB::InputStream& is, osgSlug::ShapeDrawable& drawable) {
	try {
		drawable.compile();
	} catch(const std::exception& error) {
		is.throwException(std::string(drawable.className()) + " '" + drawable.getName() + "' in a scene file: " + error.what());
		return false;
	}

	return true;
}

} // namespace osgSlug::serializers
