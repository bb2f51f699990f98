#pragma once

// One of an osgSlug::Atlas' textures on the GPU. Each graphics context allocates it with spare
// rows (half as many again), so that the rows a growing atlas appends upload alone
// (glTexSubImage2D of the rows from the one the last upload ended in); only an atlas that
// outgrows them makes the context allocate anew and upload everything. Uploads read the atlas'
// bytes under its lock, since the update thread may be growing it while a draw thread applies.

#include <cstdint>

#include <osg/Texture2D>
#include <osg/buffered_value>
#include <osg/observer_ptr>

namespace osgSlug {

class Atlas;

class AtlasTexture: public osg::Texture2D {
public:
	enum class Source : uint8_t { Curves, Bands, Gradients };

	// Uploads nothing (what META_StateAttribute's cloneType makes).
	AtlasTexture();
	AtlasTexture(Atlas& atlas, Source source);
	AtlasTexture(const AtlasTexture& other, const osg::CopyOp& copyop = osg::CopyOp::SHALLOW_COPY);

	META_StateAttribute(osgSlug, AtlasTexture, TEXTURE)

	// Makes this texture `source` of `atlas` (what a scene file's reader does after cloneType()).
	void setSource(Atlas& atlas, Source source);
	// Null once the atlas is gone.
	Atlas* getAtlas() const;
	Source getSource() const { return _source; }

	// Equal only for the same texture of the same atlas (Texture2D compares images, and these
	// have none).
	int compare(const osg::StateAttribute& other) const override;

	// Binds the texture on the current context after uploading what the atlas added since this
	// context's last upload.
	void apply(osg::State& state) const override;

	void resizeGLObjectBuffers(unsigned int maxSize) override;
	void releaseGLObjects(osg::State* state = nullptr) const override;

protected:
	~AtlasTexture() override = default;

private:
	// What one context holds: the atlas revision and texel count it uploaded, and its rows.
	struct Upload {
		uint64_t revision = 0;
		std::size_t texels = 0;
		uint32_t capacity = 0;
	};

	// Allocates `rows` rows on the current context (discarding an older, smaller allocation).
	TextureObject* allocate(osg::State& state, uint32_t rows) const;

	osg::observer_ptr<Atlas> _atlas;
	Source _source = Source::Curves;
	mutable osg::buffered_object<Upload> _uploads;
};

} // namespace osgSlug
