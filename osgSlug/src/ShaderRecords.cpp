#include "ShaderRecords.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include <slughorn/detail/texture_layout.hpp>
#include <slughorn/ray_walk.hpp>


namespace osgSlug::records {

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
	// An empty shape has no block to read its tables from.
	const auto blockChannel = [&](uint32_t texel, uint32_t channel) { return bandValue(bandTexture, bandBase + texel, channel); };
	const auto bands = [&](bool indirect, uint32_t bandMax, uint32_t table) {
		return slughorn::layout::bandCount(indirect && !shape.empty(), bandMax, table, blockChannel);
	};
	const uint32_t bandsY = bands(shape.bandIndirectY, shape.bandMaxY, 0);
	const uint32_t bandsX = bands(shape.bandIndirectX, shape.bandMaxX, slughorn::layout::tableXStart(shape.bandIndirectY));
	const uint32_t headerBase = slughorn::layout::headerStart(shape.bandIndirectX, shape.bandIndirectY);
	// 0 = no cell table.
	const uint32_t cellBase = shape.bandCells ? slughorn::layout::cellTableStart(shape.bandIndirectX, shape.bandIndirectY, bandsX, bandsY) : 0u;
	const uint32_t flags = (shape.bandIndirectX ? FLAG_INDIRECT_X : 0u) | (shape.bandIndirectY ? FLAG_INDIRECT_Y : 0u) |
		(shape.fillRule == slughorn::FillRule::EvenOdd ? FLAG_EVEN_ODD : 0u) | (shape.windingOverlaps ? FLAG_OVERLAPS : 0u);

	const slughorn::RayWalk walk = slughorn::rayWalk(shape, atlas.getCurveTextureData(), bandTexture);

	return {
		osg::Vec4(shape.bandScaleX, shape.bandScaleY, shape.bandOffsetX, shape.bandOffsetY),
		osg::Vec4ui(bandBase, shape.curveTexY * bandTexture.width + shape.curveTexX, shape.bandMaxX | shape.bandMaxY << 8 | cellBase << 16, flags | headerBase << 8 | bandsY << 16),
		osg::Vec4(shape.frameX, shape.frameY, shape.frameSize, 0.0f), osg::Vec4(walk.splitX, walk.splitY, walk.spanX, walk.spanY)};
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
	const bool sweep = gradient.type == slughorn::GradientInfo::Type::Sweep;
	// A radial's focal point at angle a: gradient space turned by -a puts it on +x, where the
	// shader takes it (a turn about the end circle's center keeps both circles circles).
	const double focal = std::hypot(double(gradient.focalX), double(gradient.focalY));
	const double c = focal > 0 ? gradient.focalX / focal : 1.0;
	const double s = focal > 0 ? gradient.focalY / focal : 0.0;
	const slughorn::Matrix& g = gradient.transform;
	const double xx = c * g.xx + s * g.yx;
	const double xy = c * g.xy + s * g.yy;
	const double x0 = c * g.x0 + s * g.y0;
	const double yx = c * g.yx - s * g.xx;
	const double yy = c * g.yy - s * g.xy;
	const double y0 = c * g.y0 - s * g.x0;
	const double size = shape.frameSize;
	const double k = sweep ? 1.0 : size;
	const double divide = sweep ? size : 1.0;
	const double tx = (xx * shape.frameX + xy * shape.frameY + x0) / divide;
	const double ty = (yx * shape.frameX + yy * shape.frameY + y0) / divide;
	const float kind = gradient.type == slughorn::GradientInfo::Type::Linear ? GRADIENT_LINEAR : (sweep ? GRADIENT_SWEEP : gradient.innerRadius);

	r.gradientMeta = osg::Vec4(float(layer.gradientId), float(tx), float(ty), kind);
	r.gradientXform = osg::Vec4(float(xx * k), float(yx * k), float(xy * k), float(yy * k));
	r.gradientMode = osg::Vec4(float(gradient.spread), float(focal), 0.0f, 0.0f);

	return r;
}

} // namespace osgSlug::records
