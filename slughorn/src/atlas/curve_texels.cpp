#include "atlas/curve_texels.hpp"

#include <cstring>

namespace slughorn {

namespace {

// True when curve i starts where curve i - 1 ends: it shares that texel.
bool continues(const Curves& curves, std::size_t i) {
	return i > 0 && curves[i - 1].x3 == curves[i].x1 && curves[i - 1].y3 == curves[i].y1;
}

} // namespace

uint32_t curveRunCount(const Curves& localCurves) {
	uint32_t runs = 0;

	for(std::size_t i = 0; i < localCurves.size(); i++) runs += continues(localCurves, i) ? 0 : 1;

	return runs;
}

void appendCurveTexels(const Curves& localCurves, uint32_t runs, std::vector<uint8_t>& bytes, std::vector<uint32_t>* curveTexel) {
	const std::size_t count = localCurves.size();
	const std::size_t start = bytes.size();

	bytes.resize(start + (count + runs) * CURVE_TEXEL_BYTES);

	if(curveTexel) curveTexel->resize(count);

	uint8_t* out = bytes.data() + start;
	uint32_t texel = 0;
	const auto put = [&](slug_t a, slug_t b, slug_t c, slug_t d) {
		const slug_t values[4] = {a, b, c, d};

		std::memcpy(out + std::size_t(texel) * CURVE_TEXEL_BYTES, values, CURVE_TEXEL_BYTES);
		texel++;
	};

	for(std::size_t i = 0; i < count; i++) {
		const Curve& c = localCurves[i];

		if(i > 0 && !continues(localCurves, i)) put(localCurves[i - 1].x3, localCurves[i - 1].y3, 0, 0);

		if(curveTexel) (*curveTexel)[i] = texel;

		put(c.x1, c.y1, c.x2, c.y2);
	}

	if(count > 0) put(localCurves.back().x3, localCurves.back().y3, 0, 0);
}

} // namespace slughorn
