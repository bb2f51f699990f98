#include "ShaderRecords.hpp"

#include <bit>
#include <stdexcept>
#include <string>

#include <slughorn/detail/texture_layout.hpp>
#include <slughorn/ray_walk.hpp>

#include "osgSlug/Atlas.hpp"

namespace osgSlug::records {

static_assert(SHAPE_UINTS * sizeof(uint32_t) == Atlas::SHAPE_RECORD_BYTES, "the shape buffer's record size");

namespace {

// The u16 at `texel`, channel `channel` of the band texture.
uint32_t bandValue(const slughorn::Atlas::TextureData& bands, std::size_t texel, std::size_t channel) {
	const std::size_t at = (texel * slughorn::layout::CHANNELS + channel) * 2;

	if(at + 1 >= bands.bytes.size()) throw std::out_of_range("osgSlug: band texel " + std::to_string(texel) + " is outside the band texture");

	return uint32_t(bands.bytes[at]) | uint32_t(bands.bytes[at + 1]) << 8;
}

} // namespace

ShapeRecord shapeRecord(const slughorn::Shape& shape, const slughorn::Atlas& atlas) {
	const slughorn::Atlas::TextureData& bandTexture = atlas.getBandTextureData();
	const uint32_t bandBase = shape.bandTexY * bandTexture.width + shape.bandTexX;
	// An indirect axis' band count is its table's last slot + 1; the Y table comes first.
	const uint32_t tableX = shape.bandIndirectY ? slughorn::layout::INDIRECTION_TEXELS : 0u;
	const auto bands = [&](bool indirect, uint32_t bandMax, uint32_t table) {
		if(!indirect || shape.empty()) return bandMax + 1;

		return bandValue(bandTexture, bandBase + table + slughorn::layout::INDIRECTION_TEXELS - 1, slughorn::layout::CHANNELS - 1) + 1;
	};
	const uint32_t bandsY = bands(shape.bandIndirectY, shape.bandMaxY, 0);
	const uint32_t headerBase = slughorn::layout::headerStart(shape.bandIndirectX, shape.bandIndirectY);
	// The cell table follows the headers; 0 = none.
	const uint32_t cellBase = shape.bandCells ? headerBase + slughorn::layout::headerTexels(bandsY + bands(shape.bandIndirectX, shape.bandMaxX, tableX)) : 0u;
	const uint32_t flags = (shape.bandIndirectX ? FLAG_INDIRECT_X : 0u) | (shape.bandIndirectY ? FLAG_INDIRECT_Y : 0u) |
		(shape.fillRule == slughorn::FillRule::EvenOdd ? FLAG_EVEN_ODD : 0u) | (shape.windingOverlaps ? FLAG_OVERLAPS : 0u);

	const slughorn::RayWalk walk = slughorn::rayWalk(shape, atlas.getCurveTextureData(), bandTexture);

	return {
		osg::Vec4(shape.bandScaleX, shape.bandScaleY, shape.bandOffsetX, shape.bandOffsetY),
		osg::Vec4ui(bandBase, shape.curveTexY * bandTexture.width + shape.curveTexX, shape.bandMaxX | shape.bandMaxY << 8 | cellBase << 16, flags | headerBase << 8 | bandsY << 16),
		osg::Vec4(shape.frameX, shape.frameY, shape.frameSize, 0.0f), osg::Vec4(walk.splitX, walk.splitY, walk.spanX, walk.spanY)};
}

void appendShape(std::vector<uint32_t>& buffer, const slughorn::Shape& shape, const slughorn::Atlas& atlas) {
	const ShapeRecord r = shapeRecord(shape, atlas);

	for(int i = 0; i < 4; i++) buffer.push_back(std::bit_cast<uint32_t>(r.bandXform[i]));
	for(int i = 0; i < 4; i++) buffer.push_back(r.data[i]);
	for(int i = 0; i < 4; i++) buffer.push_back(std::bit_cast<uint32_t>(r.frame[i]));
	for(int i = 0; i < 4; i++) buffer.push_back(std::bit_cast<uint32_t>(r.walk[i]));
}

LayerRecord layerRecord(const slughorn::Atlas& atlas, const slughorn::Layer& layer, const slughorn::Shape& shape) {
	LayerRecord r;

	r.color = osg::Vec4(layer.color.r, layer.color.g, layer.color.b, layer.color.a);
	r.effectData = osg::Vec4(float(layer.effectId), float(shape.index), layer.visible ? layer.scale : 0.0f, layer.effectParam);

	if(layer.gradientId == 0) return r;

	if(layer.gradientId > atlas.gradients().size())
		throw std::out_of_range("osgSlug: layer '" + layer.key.str() + "' uses gradient " + std::to_string(layer.gradientId) + " but the atlas has " + std::to_string(atlas.gradients().size()));

	// The gradient maps em to gradient space, q = M em + t, and em = frame + frameSize local.
	// Sweep only needs the angle of q, which any positive scale keeps, so its matrix stays M
	// (whose determinant encodes the arc span) and q is divided by frameSize instead.
	const slughorn::GradientInfo& gradient = atlas.gradients()[layer.gradientId - 1];
	const slughorn::Matrix& m = gradient.transform;
	const bool sweep = gradient.type == slughorn::GradientInfo::Type::Sweep;
	const double size = shape.frameSize;
	const double k = sweep ? 1.0 : size;
	const double divide = sweep ? size : 1.0;
	const double tx = (double(m.xx) * shape.frameX + double(m.xy) * shape.frameY + m.x0) / divide;
	const double ty = (double(m.yx) * shape.frameX + double(m.yy) * shape.frameY + m.y0) / divide;
	const float kind = gradient.type == slughorn::GradientInfo::Type::Linear ? GRADIENT_LINEAR : (sweep ? GRADIENT_SWEEP : gradient.innerRadius);

	r.gradientMeta = osg::Vec4(float(layer.gradientId), float(tx), float(ty), kind);
	r.gradientXform = osg::Vec4(float(m.xx * k), float(m.yx * k), float(m.xy * k), float(m.yy * k));

	return r;
}

} // namespace osgSlug::records
