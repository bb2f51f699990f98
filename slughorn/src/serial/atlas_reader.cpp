// A document of this library's layout back into a built atlas (FORMAT.md, "Atlas files").
// Every count, index and offset is checked before use; Atlas::restore() then checks what the
// parts must agree on, down to every band list, curve reference and (unless the file's content
// digest vouches for them) cell (its errors name the shape's field).

#include <stdexcept>

#include "bands/band_block.hpp"
#include "serial/content_digest.hpp"
#include "serial/curve_runs.hpp"
#include "serial/curve_texture.hpp"
#include "serial/document.hpp"
#include "serial/names.hpp"
#include "serial/shape_check.hpp"
#include "serial/shape_table.hpp"
#include "serial/splits.hpp"
#include "slughorn/serial.hpp"
#include "slughorn/detail/texture_layout.hpp"

namespace slughorn::serial::detail {

namespace {

template<typename Enum, std::size_t N>
Enum enumOf(const std::array<std::pair<const char*, Enum>, N>& names, const Field& field) {
	const std::string& text = field.str();

	for(const auto& [name, value] : names)
		if(text == name) return value;

	std::string known;

	for(const auto& [name, value] : names) known += std::string(known.empty() ? "" : ", ") + name;

	field.fail("is '" + text + "', not one of " + known);
}

Color colorOf(const Field& field) {
	if(field.size() != 4) field.fail("has " + std::to_string(field.size()) + " components, not 4 (r, g, b, a)");

	return {field.at(0).f32(), field.at(1).f32(), field.at(2).f32(), field.at(3).f32()};
}

// Splits as stored (checked), or (left out) the uniform splits of the axis's bands.
std::vector<slug_t> splitsOf(const Field& f, const char* key, uint32_t bandMax, uint32_t index) {
	if(!f.has(key)) return uniformSplits(bandMax);

	const Field field = f[key];
	std::vector<slug_t> splits;
	const std::size_t n = field.size(Atlas::MAX_BANDS - 1);

	for(std::size_t i = 0; i < n; i++) splits.push_back(field.at(i).f32());

	checkSplits(splits, index, key, f.source());

	return splits;
}

// A shape of the JSON form (curves come from the curve runs).
Shape shapeOf(const Field& f, uint32_t index) {
	Shape s;

	s.key = f["key"].key();
	s.advance = f["advance"].f32();
	s.bearingX = f["bearing_x"].f32();
	s.bearingY = f["bearing_y"].f32();
	s.width = f["width"].f32();
	s.height = f["height"].f32();
	s.originX = f["origin_x"].f32();
	s.originY = f["origin_y"].f32();
	s.fillRule = enumOf(FILL_RULES, f["fill_rule"]);
	s.frameX = f["frame_x"].f32();
	s.frameY = f["frame_y"].f32();
	s.frameSize = f["frame_size"].f32();
	s.index = index;
	s.bandTexX = f["band_tex_x"].u32();
	s.bandTexY = f["band_tex_y"].u32();
	s.bandMaxX = f["band_max_x"].u32(Atlas::MAX_BANDS - 1);
	s.bandMaxY = f["band_max_y"].u32(Atlas::MAX_BANDS - 1);
	s.bandScaleX = f["band_scale_x"].f32();
	s.bandScaleY = f["band_scale_y"].f32();
	s.bandOffsetX = f["band_offset_x"].f32();
	s.bandOffsetY = f["band_offset_y"].f32();
	s.bandIndirectX = f["band_indirect_x"].boolean();
	s.bandIndirectY = f["band_indirect_y"].boolean();
	s.bandCells = f["band_cells"].boolean();
	s.windingOverlaps = f["winding_overlaps"].boolean();
	s.splitsX = splitsOf(f, "splits_x", s.bandMaxX, index);
	s.splitsY = splitsOf(f, "splits_y", s.bandMaxY, index);

	return s;
}

// The shapes: a binary table (.slugb) or JSON objects (.slug).
std::vector<Shape> shapesOf(const Document& document, const Field& root) {
	const Field shapes = root["shapes"];

	if(shapes.json().is_array()) {
		const std::size_t count = shapes.size();
		std::vector<Shape> out;

		out.reserve(count);

		for(std::size_t i = 0; i < count; i++) out.push_back(shapeOf(shapes.at(i), static_cast<uint32_t>(i)));

		return out;
	}

	const uint32_t index = viewIndex(document, shapes);
	const Field views = root["bufferViews"];
	const Field view = views.at(index);
	const std::string& format = view["format"].str();

	if(format != SHAPE_TABLE_FORMAT) view["format"].fail("is '" + format + "', not '" + SHAPE_TABLE_FORMAT + "'");

	return decodeShapeTable(document.views.at(index), view["count"].u32(), view, root.source());
}

CompositeShape compositeOf(const Field& f, std::size_t gradientCount) {
	CompositeShape composite;
	const Field layers = f["layers"];
	const std::size_t n = layers.size();

	composite.advance = f["advance"].f32();
	composite.layers.reserve(n);

	for(std::size_t i = 0; i < n; i++) {
		const Field l = layers.at(i);
		const Field transform = l["transform"];
		Layer layer;

		if(transform.size() != 3) transform.fail("has " + std::to_string(transform.size()) + " components, not 3 (x, y, z)");

		layer.key = l["key"].key();
		layer.color = colorOf(l["color"]);
		layer.transform = {transform.at(0).f32(), transform.at(1).f32(), transform.at(2).f32()};
		layer.scale = l["scale"].f32();
		layer.effectId = l["effect_id"].u32();
		layer.gradientId = l["gradient_id"].u32(static_cast<uint32_t>(gradientCount));
		layer.expand = l["expand"].f32();
		layer.visible = l["visible"].boolean();
		layer.effectParam = l["effect_param"].f32();
		composite.layers.push_back(layer);
	}

	return composite;
}

GradientInfo gradientOf(const Field& f) {
	GradientInfo g;
	const Field m = f["transform"];
	const Field stops = f["stops"];
	const std::size_t n = stops.size();

	if(m.size() != 6) m.fail("has " + std::to_string(m.size()) + " entries, not 6 (xx, yx, xy, yy, x0, y0)");

	g.type = enumOf(GRADIENT_TYPES, f["type"]);
	g.transform = {m.at(0).f32(), m.at(1).f32(), m.at(2).f32(), m.at(3).f32(), m.at(4).f32(), m.at(5).f32()};
	g.innerRadius = f["inner_radius"].f32();

	// Format 3 (absent: pad, concentric).
	if(f.has("spread")) g.spread = enumOf(GRADIENT_SPREADS, f["spread"]);

	if(f.has("focal")) {
		const Field focal = f["focal"];

		if(focal.size() != 2) focal.fail("has " + std::to_string(focal.size()) + " entries, not 2 (x, y)");

		g.focalX = focal.at(0).f32();
		g.focalY = focal.at(1).f32();
	}

	for(std::size_t i = 0; i < n; i++) g.stops.push_back({stops.at(i)["t"].f32(), colorOf(stops.at(i)["color"])});

	// Named by its field here (Atlas::restore checks it again, by gradient number).
	if(const std::string problem = validateGradient(g); !problem.empty()) f.fail(problem);

	return g;
}

Atlas::TextureData textureOf(const Document& document, const Field& index, const char* format, Atlas::TextureFormat type,
	uint32_t texelBytes, uint32_t width) {
	const TextureView view = textureView(document, index, format, texelBytes, width);

	return {view.width, view.height, type, std::vector<uint8_t>(view.bytes.begin(), view.bytes.end())};
}

// Atlas::restore(), its errors as ReadErrors naming the shape's field.
Atlas restoreChecked(Atlas::BuiltParts parts, const std::string& source) {
	try {
		return Atlas::restore(std::move(parts));
	} catch(const BandBlockError& error) {
		throw ReadError(source, "shapes[" + std::to_string(error.shapeIndex()) + "]" + (error.field().empty() ? "" : "." + error.field()), error.problem());
	} catch(const std::invalid_argument& error) {
		throw ReadError(source, "", error.what());
	}
}

} // namespace

uint32_t viewIndex(const Document& document, const Field& indexField) {
	if(document.views.empty()) indexField.fail("refers to a bufferView, but there are none");

	return indexField.u32(static_cast<uint32_t>(document.views.size() - 1));
}

TextureView textureView(const Document& document, const Field& indexField, const char* format, uint32_t texelBytes, uint32_t width) {
	const Field root(document.json, indexField.source());
	const uint32_t index = viewIndex(document, indexField);
	const Field views = root["bufferViews"];
	const Field view = views.at(index);
	const std::string& actual = view["format"].str();

	if(actual != format) view["format"].fail("is '" + actual + "', not '" + format + "'");

	TextureView out;

	out.width = view["width"].u32(Atlas::MAX_TEXTURE_WIDTH);
	out.height = view["height"].u32(Atlas::MAX_TEXTURE_HEIGHT);
	out.bytes = document.views.at(index);

	if(width != 0 && out.width != width) view["width"].fail("is " + std::to_string(out.width) + ", not " + std::to_string(width));
	if(uint64_t(out.width) * out.height * texelBytes != out.bytes.size())
		view["byteLength"].fail("is " + std::to_string(out.bytes.size()) + ", but " + std::to_string(out.width) + " x " +
			std::to_string(out.height) + " texels of " + format + " take " + std::to_string(uint64_t(out.width) * out.height * texelBytes));

	return out;
}

Atlas decodeAtlas(const Document& document, const std::string& source) {
	const Field root(document.json, source);
	Atlas::BuiltParts parts;

	parts.width = root["width"].u32(Atlas::MAX_TEXTURE_WIDTH);

	if(parts.width < 16 || (parts.width & (parts.width - 1)) != 0)
		root["width"].fail("is " + std::to_string(parts.width) + ", not a power of two in [16, " + std::to_string(Atlas::MAX_TEXTURE_WIDTH) + "]");

	parts.textures.bandTexture = textureOf(document, root["band_texture"], BAND_TEXTURE_FORMAT, Atlas::TextureFormat::RGBA16UI, 8, parts.width);
	parts.textures.gradientTexture = textureOf(document, root["gradient_texture"], GRADIENT_TEXTURE_FORMAT, Atlas::TextureFormat::RGBA8, 4, 0);

	const Field stats = root["packing_stats"];

	for(const auto& [name, member] : PACKING_STATS) parts.stats.*member = stats[name].u32();

	const Field gradients = root["gradients"];
	const std::size_t gradientCount = gradients.size();

	for(std::size_t i = 0; i < gradientCount; i++) parts.gradients.push_back(gradientOf(gradients.at(i)));

	parts.shapes = shapesOf(document, root);

	const Field curvesIndex = root["curves"];
	const uint32_t curvesView = viewIndex(document, curvesIndex);
	const Field views = root["bufferViews"];
	const Field curvesMeta = views.at(curvesView);
	const std::string& curvesFormat = curvesMeta["format"].str();

	if(curvesFormat != CURVE_RUNS_FORMAT) curvesMeta["format"].fail("is '" + curvesFormat + "', not '" + CURVE_RUNS_FORMAT + "'");

	std::vector<Curves> curves = decodeCurveRuns(document.views.at(curvesView), parts.shapes.size(), curvesMeta);

	for(std::size_t i = 0; i < parts.shapes.size(); i++) parts.shapes[i].curves = std::move(curves[i]);

	// The curve texture and each shape's place in it are rebuilt from the curves.
	std::vector<std::size_t> bases;

	parts.textures.curveTexture = packCurveTexture(parts.shapes, parts.width, bases);

	if(parts.textures.curveTexture.height > Atlas::MAX_TEXTURE_HEIGHT)
		curvesMeta.fail("the curves need " + std::to_string(parts.textures.curveTexture.height) + " rows of curve texture at width " +
			std::to_string(parts.width) + ", more than " + std::to_string(Atlas::MAX_TEXTURE_HEIGHT));

	const uint32_t shift = layout::widthShift(parts.width);

	for(std::size_t i = 0; i < parts.shapes.size(); i++) {
		Shape& shape = parts.shapes[i];

		shape.curveTexX = static_cast<uint32_t>(bases[i] & (parts.width - 1));
		shape.curveTexY = static_cast<uint32_t>(bases[i] >> shift);
	}

	const Field composites = root["composites"];
	const std::size_t compositeCount = composites.size();

	for(std::size_t i = 0; i < compositeCount; i++)
		parts.composites.emplace_back(composites.at(i)["key"].key(), compositeOf(composites.at(i), gradientCount));

	// A digest that matches vouches for the bytes the cell tables are checked against (a binary
	// shape table included), so that check is left out. One that does not is refused, after the
	// full checks had their chance to name the field that changed.
	const bool digestStored = root.has(CONTENT_DIGEST_FIELD);
	const std::string computed = digestStored ? digestText(contentDigest(parts.width, document.views)) : std::string();
	const bool digestMatches = digestStored && root[CONTENT_DIGEST_FIELD].str() == computed;

	parts.checkCellTables = !(digestMatches && !root["shapes"].json().is_array());

	Atlas atlas = restoreChecked(std::move(parts), source);

	if(digestStored && !digestMatches)
		root[CONTENT_DIGEST_FIELD].fail("is '" + root[CONTENT_DIGEST_FIELD].str() + "', but the file's width and bufferViews give '" + computed +
			"': its bytes changed after it was written");

	return atlas;
}

} // namespace slughorn::serial::detail
