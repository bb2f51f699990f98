// A built atlas as a document of this library's layout (FORMAT.md, "Atlas files").

#include <cmath>
#include <stdexcept>

#include "serial/content_digest.hpp"
#include "serial/curve_runs.hpp"
#include "serial/curve_texture.hpp"
#include "serial/document.hpp"
#include "serial/names.hpp"
#include "serial/shape_table.hpp"
#include "serial/splits.hpp"
#include "slughorn/serial.hpp"

namespace slughorn::serial::detail {

namespace {

// A float as JSON (its exact double value, which reads back to the same float).
Json number(slug_t value, const Key& owner, const char* field) {
	if(!std::isfinite(value))
		throw std::invalid_argument("slughorn::serial: '" + owner.str() + "' has a non-finite " + field + "; atlas files hold finite values only");

	return double(value);
}

Json keyJson(const Key& key) {
	if(key.isCodepoint()) return {{"type", "codepoint"}, {"value", key.codepoint()}};

	return {{"type", "name"}, {"value", key.name()}};
}

Json colorJson(const Color& c, const Key& owner, const char* field) {
	return Json::array({number(c.r, owner, field), number(c.g, owner, field), number(c.b, owner, field), number(c.a, owner, field)});
}

Json splitsJson(const std::vector<slug_t>& splits, const Key& owner) {
	Json out = Json::array();

	for(slug_t s : splits) out.push_back(number(s, owner, "split"));

	return out;
}

Json textureView(const Atlas::TextureData& texture, const char* format) {
	return {{"byteLength", texture.bytes.size()}, {"format", format}, {"width", texture.width}, {"height", texture.height}};
}

template<typename Enum, std::size_t N>
const char* nameOf(const std::array<std::pair<const char*, Enum>, N>& names, Enum value) {
	for(const auto& [name, v] : names)
		if(v == value) return name;

	throw std::logic_error("slughorn::serial: an enumeration value has no file name");
}

Json shapeJson(const Shape& s) {
	const Key& k = s.key;
	Json shape = {{"key", keyJson(k)}, {"advance", number(s.advance, k, "advance")}, {"bearing_x", number(s.bearingX, k, "bearing_x")},
		{"bearing_y", number(s.bearingY, k, "bearing_y")}, {"width", number(s.width, k, "width")},
		{"height", number(s.height, k, "height")}, {"origin_x", number(s.originX, k, "origin_x")},
		{"origin_y", number(s.originY, k, "origin_y")}, {"fill_rule", nameOf(FILL_RULES, s.fillRule)},
		{"frame_x", number(s.frameX, k, "frame_x")}, {"frame_y", number(s.frameY, k, "frame_y")},
		{"frame_size", number(s.frameSize, k, "frame_size")}, {"band_tex_x", s.bandTexX}, {"band_tex_y", s.bandTexY}, {"band_max_x", s.bandMaxX}, {"band_max_y", s.bandMaxY},
		{"band_scale_x", number(s.bandScaleX, k, "band_scale_x")}, {"band_scale_y", number(s.bandScaleY, k, "band_scale_y")},
		{"band_offset_x", number(s.bandOffsetX, k, "band_offset_x")}, {"band_offset_y", number(s.bandOffsetY, k, "band_offset_y")},
		{"band_indirect_x", s.bandIndirectX}, {"band_indirect_y", s.bandIndirectY}, {"band_cells", s.bandCells}, {"winding_overlaps", s.windingOverlaps}};

	// Uniform splits are left out: the reader rebuilds them from the band count.
	if(!hasUniformSplits(s.splitsX, s.bandMaxX)) shape["splits_x"] = splitsJson(s.splitsX, k);
	if(!hasUniformSplits(s.splitsY, s.bandMaxY)) shape["splits_y"] = splitsJson(s.splitsY, k);

	return shape;
}

Json compositeJson(const Key& key, const CompositeShape& composite) {
	Json layers = Json::array();

	for(const Layer& l : composite.layers) {
		layers.push_back({{"key", keyJson(l.key)}, {"color", colorJson(l.color, key, "layer color")},
			{"transform", Json::array({number(l.transform.x, key, "layer transform"), number(l.transform.y, key, "layer transform"),
				number(l.transform.z, key, "layer transform")})},
			{"scale", number(l.scale, key, "layer scale")}, {"effect_id", l.effectId}, {"gradient_id", l.gradientId},
			{"expand", number(l.expand, key, "layer expand")}, {"visible", l.visible},
			{"effect_param", number(l.effectParam, key, "layer effect_param")}});
	}

	return {{"key", keyJson(key)}, {"advance", number(composite.advance, key, "advance")}, {"layers", std::move(layers)}};
}

Json gradientJson(std::size_t index, const GradientInfo& g) {
	const Key owner("gradient " + std::to_string(index + 1));
	const Matrix& m = g.transform;
	Json stops = Json::array();

	for(const GradientStop& stop : g.stops)
		stops.push_back({{"t", number(stop.t, owner, "stop t")}, {"color", colorJson(stop.color, owner, "stop color")}});

	Json json = {{"type", nameOf(GRADIENT_TYPES, g.type)},
		{"transform", Json::array({number(m.xx, owner, "transform"), number(m.yx, owner, "transform"), number(m.xy, owner, "transform"),
			number(m.yy, owner, "transform"), number(m.x0, owner, "transform"), number(m.y0, owner, "transform")})},
		{"inner_radius", number(g.innerRadius, owner, "inner_radius")}, {"stops", std::move(stops)}};

	// Format 3's fields, only where they differ from what format 2 means.
	if(g.spread != GradientInfo::Spread::Pad) json["spread"] = nameOf(GRADIENT_SPREADS, g.spread);
	if(g.offCenter()) json["focal"] = Json::array({number(g.focalX, owner, "focal"), number(g.focalY, owner, "focal")});

	return json;
}

// The lowest format version that holds the atlas (serial.hpp).
uint32_t formatVersionOf(const Atlas& atlas) {
	for(const GradientInfo& g : atlas.gradients())
		if(g.spread != GradientInfo::Spread::Pad || g.offCenter()) return FORMAT_VERSION;

	return OLDEST_FORMAT_VERSION;
}

// The reader rebuilds the curve texture from the curves; an atlas whose texture is not what that
// gives (a packer that no longer follows FORMAT.md) cannot be written.
void requireRebuildableCurveTexture(const Atlas& atlas) {
	std::vector<std::size_t> bases;
	const Atlas::TextureData rebuilt = packCurveTexture(atlas.shapes(), atlas.width(), bases);
	bool same = rebuilt == atlas.getCurveTextureData();

	for(std::size_t i = 0; same && i < bases.size(); i++) {
		const Shape& s = atlas.shapes()[i];

		same = std::size_t(s.curveTexY) * atlas.width() + s.curveTexX == bases[i];
	}

	if(!same)
		throw std::logic_error("slughorn::serial::write: the atlas's curve texture is not the packing FORMAT.md describes "
			"(serial/curve_texture.cpp and Atlas::build disagree)");
}

// A bufferView of bytes built for the file.
Json builtView(Encoded& encoded, std::vector<uint8_t> bytes, Json meta) {
	meta["byteLength"] = bytes.size();
	encoded.buffers.push_back(std::move(bytes));
	encoded.views.emplace_back(encoded.buffers.back());

	return meta;
}

} // namespace

Encoded encodeAtlas(const Atlas& atlas, ShapeForm shapeForm) {
	if(!atlas.is_built()) throw std::logic_error("slughorn::serial::write: the atlas is not built; call build() first");
	if(atlas.hasPendingChanges())
		throw std::logic_error("slughorn::serial::write: the atlas has shapes, composites or gradients added since its last build(); call build() first");

	Encoded encoded;
	Json& json = encoded.json;
	const std::vector<Shape>& shapes = atlas.shapes();

	// Views point into the buffers: no reallocation may move them.
	encoded.buffers.reserve(2);
	json["asset"] = {{"generator", "slughorn"}, {"version", ASSET_VERSION}, {"format_version", formatVersionOf(atlas)}};
	json["width"] = atlas.width();
	json["bufferViews"] = Json::array({textureView(atlas.getBandTextureData(), BAND_TEXTURE_FORMAT),
		textureView(atlas.getGradientTextureData(), GRADIENT_TEXTURE_FORMAT)});
	encoded.views = {atlas.getBandTextureData().bytes, atlas.getGradientTextureData().bytes};
	json["band_texture"] = 0;
	json["gradient_texture"] = 1;
	json["curves"] = 2;
	json["bufferViews"].push_back(builtView(encoded, encodeCurveRuns(shapes), {{"format", CURVE_RUNS_FORMAT}}));
	requireRebuildableCurveTexture(atlas);

	if(shapeForm == ShapeForm::Table) {
		json["shapes"] = 3;
		json["bufferViews"].push_back(builtView(encoded, encodeShapeTable(shapes), {{"format", SHAPE_TABLE_FORMAT}, {"count", shapes.size()}}));
		// Every byte the band blocks are checked against is now in a view.
		json[CONTENT_DIGEST_FIELD] = digestText(contentDigest(atlas.width(), encoded.views));
	}

	else {
		Json& objects = json["shapes"] = Json::array();

		for(const Shape& shape : shapes) objects.push_back(shapeJson(shape));
	}

	Json& stats = json["packing_stats"] = Json::object();

	for(const auto& [name, member] : PACKING_STATS) stats[name] = atlas.getPackingStats().*member;

	Json& composites = json["composites"] = Json::array();

	for(const Key& key : atlas.compositeKeys()) composites.push_back(compositeJson(key, *atlas.getComposite(key)));

	Json& gradients = json["gradients"] = Json::array();

	for(std::size_t i = 0; i < atlas.gradients().size(); i++) gradients.push_back(gradientJson(i, atlas.gradients()[i]));

	return encoded;
}

} // namespace slughorn::serial::detail
