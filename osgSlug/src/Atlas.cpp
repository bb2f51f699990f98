#include "osgSlug/Atlas.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include <osg/BlendFunc>
#include <osg/Depth>

#include "AtlasShapeBuffer.hpp"
#include "AtlasTexture.hpp"
#include "ShaderRecords.hpp"

namespace osgSlug {

Atlas::Atlas(uint32_t width): slughorn::Atlas(width) {}

Atlas::Atlas(slughorn::Atlas&& atlas): slughorn::Atlas(std::move(atlas)) {}

namespace {

// The CPU side of `atlas` as it is between two packTextures().
slughorn::Atlas lockedCopy(const slughorn::Atlas& atlas, std::mutex& growMutex) {
	std::lock_guard<std::mutex> lock(growMutex);

	return atlas;
}

} // namespace

Atlas::Atlas(const Atlas& other, const osg::CopyOp& copyop): osg::Object(other, copyop), slughorn::Atlas(lockedCopy(other, other._growMutex)) {}

Atlas::~Atlas() = default;

void Atlas::packTextures() {
	{
		std::lock_guard<std::mutex> lock(_growMutex);

		if(hasPendingChanges()) build();

		_shapeRecords.reserve(shapes().size());

		for(std::size_t s = _shapeRecords.size(); s < shapes().size(); s++) _shapeRecords.push_back(records::shapeRecord(shapes()[s], *this));

		_revision.fetch_add(1, std::memory_order_release);
	}

	if(isPacked()) return;

	_curveTexture = new AtlasTexture(*this, AtlasTexture::Source::Curves);
	_bandTexture = new AtlasTexture(*this, AtlasTexture::Source::Bands);
	_gradientTexture = new AtlasTexture(*this, AtlasTexture::Source::Gradients);
	_shapeBuffer = new AtlasShapeBuffer(*this);
}

bool Atlas::packedShapeRecord(std::size_t index, records::ShapeRecord& record) const {
	std::lock_guard<std::mutex> lock(_growMutex);

	if(index >= _shapeRecords.size()) return false;

	record = _shapeRecords[index];

	return true;
}

osg::Texture2D* Atlas::getCurveTexture() const {
	return _curveTexture.get();
}

osg::Texture2D* Atlas::getBandTexture() const {
	return _bandTexture.get();
}

osg::Texture2D* Atlas::getGradientTexture() const {
	return _gradientTexture.get();
}

void Atlas::bindShapeBuffer(osg::State& state, unsigned int index) const {
	if(!_shapeBuffer) throw std::logic_error("osgSlug::Atlas::bindShapeBuffer: call packTextures() first");

	_shapeBuffer->bind(state, index);
}

void Atlas::resizeGLObjectBuffers(unsigned int maxSize) {
	if(_shapeBuffer) _shapeBuffer->resizeGLObjectBuffers(maxSize);
}

void Atlas::releaseGLObjects(osg::State* state) const {
	if(_shapeBuffer) _shapeBuffer->releaseGLObjects(state);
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
	// Bound even without gradients, which a growing atlas may gain; only drawables with a
	// gradient layer compile the code that reads it.
	stateSet->setTextureAttribute(GRADIENT_TEXTURE_UNIT, _gradientTexture.get());
	stateSet->addUniform(new osg::Uniform("osgSlug_gradientTexture", int(GRADIENT_TEXTURE_UNIT)));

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

void setQualityMode(osg::StateSet* stateSet, QualityMode mode) {
	if(mode == QualityMode::Exact) stateSet->setDefine("OSGSLUG_EXACT");

	else stateSet->removeDefine("OSGSLUG_EXACT");
}

QualityMode getQualityMode(const osg::StateSet* stateSet) {
	return stateSet->getDefinePair("OSGSLUG_EXACT") ? QualityMode::Exact : QualityMode::Rays;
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
