#include "osgSlug/Atlas.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include <osg/BlendFunc>
#include <osg/Depth>
#include <osg/Image>

#include "ShaderRecords.hpp"

namespace osgSlug {

namespace {

osg::ref_ptr<osg::Texture2D> makeTexture(const slughorn::Atlas::TextureData& data, GLint internalFormat, GLenum pixelFormat, GLenum type, bool linear, const char* name) {
	osg::ref_ptr<osg::Image> image = new osg::Image;

	// The pixels stay in the slughorn::Atlas, which lives as long as this wrapper.
	image->setImage(int(data.width), int(data.height), 1, internalFormat, pixelFormat, type,
		const_cast<unsigned char*>(data.bytes.data()), osg::Image::NO_DELETE);

	osg::ref_ptr<osg::Texture2D> texture = new osg::Texture2D(image.get());
	const osg::Texture::FilterMode filter = linear ? osg::Texture::LINEAR : osg::Texture::NEAREST;

	texture->setName(name);
	texture->setInternalFormat(internalFormat);
	texture->setSourceFormat(pixelFormat);
	texture->setSourceType(type);
	texture->setFilter(osg::Texture::MIN_FILTER, filter);
	texture->setFilter(osg::Texture::MAG_FILTER, filter);
	texture->setWrap(osg::Texture::WRAP_S, osg::Texture::CLAMP_TO_EDGE);
	texture->setWrap(osg::Texture::WRAP_T, osg::Texture::CLAMP_TO_EDGE);
	texture->setResizeNonPowerOfTwoHint(false);
	texture->setUseHardwareMipMapGeneration(false);
	texture->setUnRefImageDataAfterApply(false);

	return texture;
}

} // namespace

Atlas::Atlas(uint32_t width): slughorn::Atlas(width) {}

Atlas::Atlas(slughorn::Atlas&& atlas): slughorn::Atlas(std::move(atlas)) {}

Atlas::~Atlas() = default;

void Atlas::packTextures() {
	if(!is_built()) throw std::logic_error("osgSlug::Atlas::packTextures: build() the atlas first");

	_sharedStateSet = nullptr;

	_curveTexture = makeTexture(getCurveTextureData(), GL_RGBA32F_ARB, GL_RGBA, GL_FLOAT, false, "osgSlug curves");
	_bandTexture = makeTexture(getBandTextureData(), GL_RGBA16UI_EXT, GL_RGBA_INTEGER_EXT, GL_UNSIGNED_SHORT, false, "osgSlug bands");
	_gradientTexture = getGradientTextureData().height > 0
		? makeTexture(getGradientTextureData(), GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE, true, "osgSlug gradients")
		: nullptr;

	_shapeBuffer = new osg::UIntArray;
	_shapeBuffer->reserve(shapes().size() * records::SHAPE_UINTS);

	for(const slughorn::Shape& shape : shapes()) records::appendShape(*_shapeBuffer, shape, getBandTextureData());

	// An atlas without shapes still binds a valid (one-record) buffer.
	if(_shapeBuffer->empty()) _shapeBuffer->resize(records::SHAPE_UINTS, 0u);

	// Bound by the SSBO-path drawables at draw (binding SHAPE_BUFFER_BINDING), not by a StateSet.
	_shapeBuffer->setBufferObject(new osg::ShaderStorageBufferObject);
}

bool Atlas::usesEvenOdd() const {
	return std::any_of(shapes().begin(), shapes().end(), [](const slughorn::Shape& s) { return s.fillRule == slughorn::FillRule::EvenOdd; });
}

bool Atlas::usesWindingOverlaps() const {
	return std::any_of(shapes().begin(), shapes().end(), [](const slughorn::Shape& s) { return s.windingOverlaps; });
}

osg::StateSet* Atlas::getSharedStateSet() const {
	if(!_sharedStateSet) _sharedStateSet = createDefaultStateSet();

	return _sharedStateSet.get();
}

osg::ref_ptr<osg::StateSet> Atlas::createDefaultStateSet() const {
	if(!isPacked()) throw std::logic_error("osgSlug::Atlas::createDefaultStateSet: call packTextures() first");

	osg::ref_ptr<osg::StateSet> stateSet = new osg::StateSet;

	stateSet->setTextureAttribute(CURVE_TEXTURE_UNIT, _curveTexture.get());
	stateSet->setTextureAttribute(BAND_TEXTURE_UNIT, _bandTexture.get());
	stateSet->addUniform(new osg::Uniform("osgSlug_curveTexture", int(CURVE_TEXTURE_UNIT)));
	stateSet->addUniform(new osg::Uniform("osgSlug_bandTexture", int(BAND_TEXTURE_UNIT)));
	stateSet->setDefine("OSGSLUG_WIDTH_SHIFT", std::to_string(std::countr_zero(width())));

	if(_gradientTexture) {
		stateSet->setTextureAttribute(GRADIENT_TEXTURE_UNIT, _gradientTexture.get());
		stateSet->addUniform(new osg::Uniform("osgSlug_gradientTexture", int(GRADIENT_TEXTURE_UNIT)));
		stateSet->addUniform(new osg::Uniform("osgSlug_gradientCount", int(getGradientTextureData().height)));
	}

	// Premultiplied output over what is behind; depth tested but not written, so 3D scenes keep
	// occlusion while overlapping layers blend in draw order.
	stateSet->setAttributeAndModes(new osg::BlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA), osg::StateAttribute::ON);
	stateSet->setAttributeAndModes(new osg::Depth(osg::Depth::LEQUAL, 0.0, 1.0, false), osg::StateAttribute::ON);
	stateSet->setMode(GL_CULL_FACE, osg::StateAttribute::OFF);
	stateSet->setMode(GL_LIGHTING, osg::StateAttribute::OFF);
	stateSet->setRenderingHint(osg::StateSet::TRANSPARENT_BIN);

	if(const char* debug = std::getenv("OSGSLUG_DEBUG"); debug && *debug) {
		char* end = nullptr;
		const long mode = std::strtol(debug, &end, 10);

		if(*end != '\0' || mode < 0 || mode > 6) throw std::invalid_argument("OSGSLUG_DEBUG='" + std::string(debug) + "': expected a debug mode 0..6");

		setDebugMode(stateSet.get(), int(mode));
	}

	return stateSet;
}

void setLayerMask(osg::StateSet* stateSet, const std::vector<uint32_t>& words) {
	stateSet->removeUniform("osgSlug_layerMask");

	if(words.empty()) {
		stateSet->removeDefine("OSGSLUG_LAYER_MASK");

		return;
	}

	osg::ref_ptr<osg::Uniform> mask = new osg::Uniform(osg::Uniform::INT, "osgSlug_layerMask", int(words.size()));

	for(std::size_t i = 0; i < words.size(); i++) mask->setElement(unsigned(i), std::bit_cast<int>(words[i]));

	stateSet->addUniform(mask.get());
	stateSet->setDefine("OSGSLUG_LAYER_MASK", std::to_string(words.size()));
}

void setTextMode(osg::StateSet* stateSet, bool enabled, bool stemDarken, float gamma) {
	if(!(gamma > 0.0f) || !std::isfinite(gamma)) throw std::invalid_argument("osgSlug::setTextMode: gamma " + std::to_string(gamma) + " must be > 0");

	stateSet->removeUniform("osgSlug_stemDarken");
	stateSet->removeUniform("osgSlug_gamma");

	if(!enabled) {
		stateSet->removeDefine("OSGSLUG_TEXT");

		return;
	}

	stateSet->addUniform(new osg::Uniform("osgSlug_stemDarken", stemDarken));
	stateSet->addUniform(new osg::Uniform("osgSlug_gamma", gamma));
	stateSet->setDefine("OSGSLUG_TEXT");
}

void setFootprintPieces(osg::StateSet* stateSet, int maxPieces) {
	if(maxPieces < 1 || maxPieces > 16) throw std::invalid_argument("osgSlug::setFootprintPieces: " + std::to_string(maxPieces) + " pieces is not 1..16");

	stateSet->removeUniform("osgSlug_maxPieces");

	if(maxPieces == 1) {
		stateSet->removeDefine("OSGSLUG_FOOTPRINT");

		return;
	}

	stateSet->addUniform(new osg::Uniform("osgSlug_maxPieces", maxPieces));
	stateSet->setDefine("OSGSLUG_FOOTPRINT");
}

void setDebugMode(osg::StateSet* stateSet, int mode) {
	if(mode < 0 || mode > 6) throw std::invalid_argument("osgSlug::setDebugMode: mode " + std::to_string(mode) + " is not 0..6");

	stateSet->removeUniform("osgSlug_debugMode");

	if(mode == 0) {
		stateSet->removeDefine("OSGSLUG_DEBUG");

		return;
	}

	stateSet->addUniform(new osg::Uniform("osgSlug_debugMode", mode));
	stateSet->setDefine("OSGSLUG_DEBUG");
}

} // namespace osgSlug
