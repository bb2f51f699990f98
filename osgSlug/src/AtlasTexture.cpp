#include "AtlasTexture.hpp"

#include <algorithm>
#include <bit>
#include <mutex>

#include <osg/GLExtensions>
#include <osg/Notify>
#include <osg/State>

#include "osgSlug/Atlas.hpp"

namespace osgSlug {

namespace {

struct Format {
	GLint internalFormat;
	GLenum pixelFormat;
	GLenum type;
	std::size_t texelBytes;
	bool linear;
	const char* name;
};

Format formatOf(AtlasTexture::Source source) {
	switch(source) {
	case AtlasTexture::Source::Curves: return {GL_RGBA32F_ARB, GL_RGBA, GL_FLOAT, 16, false, "osgSlug curves"};
	case AtlasTexture::Source::Bands: return {GL_RGBA16UI_EXT, GL_RGBA_INTEGER_EXT, GL_UNSIGNED_SHORT, 8, false, "osgSlug bands"};
	case AtlasTexture::Source::Gradients: return {GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE, 4, true, "osgSlug gradients"};
	}

	return {};
}

const slughorn::Atlas::TextureData& dataOf(const Atlas& atlas, AtlasTexture::Source source) {
	switch(source) {
	case AtlasTexture::Source::Curves: return atlas.getCurveTextureData();
	case AtlasTexture::Source::Bands: return atlas.getBandTextureData();
	case AtlasTexture::Source::Gradients: break;
	}

	return atlas.getGradientTextureData();
}

// Texels in use: built shapes fill the curve and band textures up to a texel of a row, gradients
// whole rows.
std::size_t usedTexels(const Atlas& atlas, AtlasTexture::Source source) {
	switch(source) {
	case AtlasTexture::Source::Curves: return atlas.getPackingStats().curveTexels;
	case AtlasTexture::Source::Bands: return atlas.getPackingStats().bandTexels;
	case AtlasTexture::Source::Gradients: break;
	}

	const slughorn::Atlas::TextureData& gradients = atlas.getGradientTextureData();

	return std::size_t(gradients.width) * gradients.height;
}

} // namespace

AtlasTexture::AtlasTexture() = default;

AtlasTexture::AtlasTexture(Atlas& atlas, Source source) {
	setSource(atlas, source);
}

AtlasTexture::AtlasTexture(const AtlasTexture& other, const osg::CopyOp& copyop):
osg::Texture2D(other, copyop), _atlas(other._atlas), _source(other._source) {}

void AtlasTexture::setSource(Atlas& atlas, Source source) {
	_atlas = &atlas;
	_source = source;
	_uploads.setAllElementsTo({});

	const Format format = formatOf(source);
	const FilterMode filter = format.linear ? LINEAR : NEAREST;

	setName(format.name);
	setInternalFormat(format.internalFormat);
	setSourceFormat(format.pixelFormat);
	setSourceType(format.type);
	setFilter(MIN_FILTER, filter);
	setFilter(MAG_FILTER, filter);
	setWrap(WRAP_S, CLAMP_TO_EDGE);
	setWrap(WRAP_T, CLAMP_TO_EDGE);
	setResizeNonPowerOfTwoHint(false);
	setUseHardwareMipMapGeneration(false);
}

Atlas* AtlasTexture::getAtlas() const {
	osg::ref_ptr<Atlas> atlas;

	return _atlas.lock(atlas) ? atlas.get() : nullptr;
}

int AtlasTexture::compare(const osg::StateAttribute& sa) const {
	COMPARE_StateAttribute_Types(AtlasTexture, sa)

	if(_atlas.get() != rhs._atlas.get()) return _atlas.get() < rhs._atlas.get() ? -1 : 1;

	COMPARE_StateAttribute_Parameter(_source)

	return 0;
}

osg::Texture::TextureObject* AtlasTexture::allocate(osg::State& state, uint32_t rows) const {
	const unsigned int contextID = state.getContextID();
	const Format format = formatOf(_source);
	const auto width = GLsizei(_source == Source::Gradients ? 256 : _atlas->width());

	if(TextureObject* old = getTextureObject(contextID)) {
		old->release();
		_textureObjectBuffer[contextID] = nullptr;
	}

	// glTexImage2D takes the internal format as a GLint, OSG's texture objects as a GLenum.
	const auto internalFormat = GLenum(format.internalFormat);
	TextureObject* object = generateAndAssignTextureObject(contextID, GL_TEXTURE_2D, 1, internalFormat, width, GLsizei(rows), 1, 0);

	object->bind();
	applyTexParameters(GL_TEXTURE_2D, state);
	glTexImage2D(GL_TEXTURE_2D, 0, format.internalFormat, width, GLsizei(rows), 0, format.pixelFormat, format.type, nullptr);
	object->setAllocated(1, internalFormat, width, GLsizei(rows), 1, 0);

	return object;
}

void AtlasTexture::apply(osg::State& state) const {
	const unsigned int contextID = state.getContextID();
	Upload& upload = _uploads[contextID];
	TextureObject* object = getTextureObject(contextID);
	osg::ref_ptr<Atlas> atlas;

	// Up to date (or no atlas to read): bind what there is.
	if(!_atlas.lock(atlas) || (object && upload.revision == atlas->_revision.load(std::memory_order_acquire))) {
		if(object) {
			object->bind();

			if(getTextureParameterDirty(contextID)) applyTexParameters(GL_TEXTURE_2D, state);
		}

		return;
	}

	std::lock_guard<std::mutex> lock(atlas->_growMutex);
	const slughorn::Atlas::TextureData& data = dataOf(*atlas, _source);
	const auto maxRows = uint32_t(std::max(1, state.get<osg::GLExtensions>()->maxTextureSize));
	const uint32_t rows = std::max(1u, data.height);

	// The atlas may grow to what this context holds, and no further.
	if(atlas->getMaxTextureHeight() > maxRows) {
		const slughorn::Atlas::Textures& built = atlas->textures();

		if(std::max({built.curveTexture.height, built.bandTexture.height, built.gradientTexture.height}) <= maxRows) atlas->setMaxTextureHeight(maxRows);
	}

	if(rows > maxRows) {
		OSG_WARN << "osgSlug::AtlasTexture: the " << formatOf(_source).name << " texture has " << rows << " rows; this context holds at most " << maxRows
				 << "; it is not uploaded" << std::endl;
		upload.revision = atlas->_revision.load(std::memory_order_relaxed);

		return;
	}

	if(!object || rows > upload.capacity) {
		// Spare rows, half as many again: appends then upload alone.
		const uint32_t capacity = std::min(maxRows, rows + rows / 2 + 1);

		object = allocate(state, capacity);
		upload = {0, 0, capacity};
	}

	else {
		object->bind();

		if(getTextureParameterDirty(contextID)) applyTexParameters(GL_TEXTURE_2D, state);
	}

	// From the row the last upload ended in (appends start inside it) to the last row.
	const Format format = formatOf(_source);
	const uint32_t shift = uint32_t(std::countr_zero(data.width));
	const auto first = uint32_t(upload.texels >> shift);
	const std::size_t rowBytes = std::size_t(data.width) * format.texelBytes;

	if(first < data.height) {
		state.unbindPixelBufferObject();
		glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
		glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
		glTexSubImage2D(GL_TEXTURE_2D, 0, 0, GLint(first), GLsizei(data.width), GLsizei(data.height - first), format.pixelFormat, format.type,
			data.bytes.data() + first * rowBytes);
		atlas->_uploadedBytes.fetch_add((data.height - first) * rowBytes, std::memory_order_relaxed);
	}

	upload.texels = usedTexels(*atlas, _source);
	upload.revision = atlas->_revision.load(std::memory_order_relaxed);
}

void AtlasTexture::resizeGLObjectBuffers(unsigned int maxSize) {
	osg::Texture2D::resizeGLObjectBuffers(maxSize);
	_uploads.resize(maxSize);
}

void AtlasTexture::releaseGLObjects(osg::State* state) const {
	osg::Texture2D::releaseGLObjects(state);

	if(state) _uploads[state->getContextID()] = {};
	else _uploads.setAllElementsTo({});
}

} // namespace osgSlug
