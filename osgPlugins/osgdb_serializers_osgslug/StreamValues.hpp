#pragma once

// slughorn values in osgDB streams (.osgt text and .osgb binary alike), shared by the wrappers:
// a key as its kind and codepoint or name, a color as four floats, a composite as its advance
// and one bracketed line per layer; every float exactly.

#include <osgDB/InputStream>
#include <osgDB/OutputStream>
#include <slughorn/composite_shape.hpp>

namespace osgSlug::serializers {

// A float that reads back as the same float: text scenes write it with 9 significant digits
// (osgDB's text streams write 6, which drops bits).
void writeExact(osgDB::OutputStream& os, float value);
float readExact(osgDB::InputStream& is);

void write(osgDB::OutputStream& os, const slughorn::Key& key);
// Sets the stream's exception (InputStream::throwException) for a key of no kind or an invalid
// one, naming it.
slughorn::Key readKey(osgDB::InputStream& is);

void write(osgDB::OutputStream& os, const slughorn::Color& color);
slughorn::Color readColor(osgDB::InputStream& is);

void write(osgDB::OutputStream& os, const slughorn::CompositeShape& composite);
slughorn::CompositeShape readComposite(osgDB::InputStream& is);

} // namespace osgSlug::serializers
