#include "StreamValues.hpp"

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

namespace osgSlug::serializers {

namespace {

// The kinds of key a stream names.
const char* const CODEPOINT = "CODEPOINT";
const char* const NAME = "NAME";

} // namespace

void writeExact(osgDB::OutputStream& os, float value) {
	if(os.isBinary()) {
		os << value;
		return;
	}

	char text[32];

	std::snprintf(text, sizeof text, "%.9g", double(value));
	os << std::string(text);
}

float readExact(osgDB::InputStream& is) {
	if(is.isBinary()) {
		float value = 0;

		is >> value;

		return value;
	}

	std::string text;

	is >> text;

	char* end = nullptr;
	const float value = std::strtof(text.c_str(), &end);

	if(text.empty() || *end != '\0') is.throwException("osgSlug: '" + text + "' is not a number");

	return value;
}

void write(osgDB::OutputStream& os, const slughorn::Key& key) {
	if(key.isCodepoint()) os << std::string(CODEPOINT) << key.codepoint();
	else {
		os << std::string(NAME);
		os.writeWrappedString(key.name());
	}
}

slughorn::Key readKey(osgDB::InputStream& is) {
	std::string kind;

	is >> kind;

	if(kind == CODEPOINT) {
		unsigned int codepoint = 0;

		is >> codepoint;

		return slughorn::Key(uint32_t(codepoint));
	}

	if(kind == NAME) {
		std::string name;

		is.readWrappedString(name);

		try {
			return slughorn::Key(name);
		} catch(const std::exception& error) {
			is.throwException("osgSlug: key '" + name + "': " + error.what());
			return {};
		}
	}

	is.throwException("osgSlug: a key is " + std::string(CODEPOINT) + " or " + NAME + ", not '" + kind + "'");

	return {};
}

void write(osgDB::OutputStream& os, const slughorn::Color& color) {
	for(const float c : {color.r, color.g, color.b, color.a}) writeExact(os, c);
}

slughorn::Color readColor(osgDB::InputStream& is) {
	slughorn::Color color;

	for(float* c : {&color.r, &color.g, &color.b, &color.a}) *c = readExact(is);

	return color;
}

void write(osgDB::OutputStream& os, const slughorn::CompositeShape& composite) {
	writeExact(os, composite.advance);
	os << static_cast<unsigned int>(composite.layers.size()) << os.BEGIN_BRACKET << std::endl;

	for(const slughorn::Layer& layer : composite.layers) {
		write(os, layer.key);
		write(os, layer.color);
		for(const float f : {layer.transform.x, layer.transform.y, layer.transform.z, layer.scale}) writeExact(os, f);
		os << layer.effectId;
		writeExact(os, layer.effectParam);
		os << layer.gradientId;
		writeExact(os, layer.expand);
		os << layer.visible << std::endl;
	}

	os << os.END_BRACKET << std::endl;
}

slughorn::CompositeShape readComposite(osgDB::InputStream& is) {
	slughorn::CompositeShape composite;
	unsigned int layers = 0;

	composite.advance = readExact(is);
	is >> layers >> is.BEGIN_BRACKET;

	for(unsigned int i = 0; i < layers && !is.getException(); i++) {
		slughorn::Layer layer;

		layer.key = readKey(is);
		layer.color = readColor(is);
		for(float* f : {&layer.transform.x, &layer.transform.y, &layer.transform.z, &layer.scale}) *f = readExact(is);
		is >> layer.effectId;
		layer.effectParam = readExact(is);
		is >> layer.gradientId;
		layer.expand = readExact(is);
		is >> layer.visible;
		composite.layers.push_back(layer);
	}

	is >> is.END_BRACKET;

	return composite;
}

} // namespace osgSlug::serializers
