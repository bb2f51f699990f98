#include "atlas/curve_texels.hpp"

#include <cstring>

namespace slughorn {

namespace {

// True when `next` starts where `previous` ends: it shares that texel.
bool continues(const Curve& previous, const Curve& next) {
	return previous.x3 == next.x1 && previous.y3 == next.y1;
}

} // namespace

uint32_t curveRunCount(const Curves& localCurves) {
	if(localCurves.empty()) return 0;

	uint32_t runs = 1;

	for(const Curve* c = localCurves.data() + 1; c != localCurves.data() + localCurves.size(); c++) runs += continues(c[-1], c[0]) ? 0 : 1;

	return runs;
}

void appendCurveTexels(const Curves& localCurves, uint32_t runs, std::vector<uint8_t>& bytes, std::vector<uint32_t>* curveTexel) {
	const std::size_t count = localCurves.size();
	const std::size_t start = bytes.size();

	if(curveTexel) curveTexel->resize(count);
	if(count == 0) return;

	bytes.resize(start + (count + runs) * CURVE_TEXEL_BYTES);

	// Pointers, not indices: both the file readers and Atlas::build() run this over every curve.
	uint8_t* const first = bytes.data() + start;
	uint8_t* out = first;
	const auto put = [&out](slug_t a, slug_t b, slug_t c, slug_t d) {
		const slug_t values[4] = {a, b, c, d};

		std::memcpy(out, values, CURVE_TEXEL_BYTES);
		out += CURVE_TEXEL_BYTES;
	};
	const Curve* curves = localCurves.data();

	for(std::size_t i = 0; i < count; i++) {
		const Curve& c = curves[i];

		if(i > 0 && !continues(curves[i - 1], c)) put(curves[i - 1].x3, curves[i - 1].y3, 0, 0);

		if(curveTexel) (*curveTexel)[i] = static_cast<uint32_t>(static_cast<std::size_t>(out - first) / CURVE_TEXEL_BYTES);

		put(c.x1, c.y1, c.x2, c.y2);
	}

	put(curves[count - 1].x3, curves[count - 1].y3, 0, 0);
}

} // namespace slughorn
