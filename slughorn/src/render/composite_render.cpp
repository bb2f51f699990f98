#include "slughorn/composite_render.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>

#include "atlas/gradient_ramp.hpp"
#include "slughorn/render.hpp"

namespace slughorn::render {

namespace {

using namespace slughorn::literals;

constexpr double BYTE_MAX = 255.0;

Color premultiplied(const Color& c) { return {c.r * c.a, c.g * c.a, c.b * c.a, c.a}; }

// Pixels a layer's reach is grown by, past its frame square: coverage reaches half a pixel past
// the curves, so pixels further out are left as they are.
constexpr double REACH_MARGIN_PIXELS = 2;

// The pixels [first, last) of a grid `size` long whose centers may lie in [low, high] (in pixels
// from the grid's edge), grown by REACH_MARGIN_PIXELS.
std::pair<uint32_t, uint32_t> pixelSpan(double low, double high, uint32_t size) {
	const double first = std::clamp(std::floor(low - REACH_MARGIN_PIXELS), 0.0, double(size));
	const double last = std::clamp(std::ceil(high + REACH_MARGIN_PIXELS), first, double(size));

	return {static_cast<uint32_t>(first), static_cast<uint32_t>(last)};
}

Color scaled(const Color& c, slug_t k) { return {c.r * k, c.g * k, c.b * k, c.a * k}; }

// Source over, premultiplied.
void blendOver(Color& dst, const Color& src) {
	const slug_t keep = 1_cv - src.a;

	dst = {src.r + dst.r * keep, src.g + dst.g * keep, src.b + dst.b * keep, src.a + dst.a * keep};
}

// t of the two-circle gradient at q (GradientInfo): the largest root of A t^2 + 2 B t + C = 0,
// where q lies on the circle of parameter t, whose radius rho + t (1 - rho) is >= 0; NaN when
// none. The roots are s / A and C / s with s = -B - sign(B) sqrt(B^2 - A C), free of cancellation.
// slug_fragment.glsl's slug_focalT is the same with the focal point on +x.
double twoCircleParameter(double qx, double qy, double fx, double fy, double rho) {
	const double delta = 1 - rho;
	const double px = qx - fx;
	const double py = qy - fy;
	const double a = fx * fx + fy * fy - delta * delta;
	const double b = px * fx + py * fy - rho * delta;
	const double c = px * px + py * py - rho * rho;
	const auto reached = [&](double t) { return rho + t * delta >= 0; };
	const double none = std::numeric_limits<double>::quiet_NaN();

	// The focal point on the end circle: 2 B t + C = 0.
	if(a == 0) {
		const double t = -c / (2 * b);

		return b != 0 && reached(t) ? t : none;
	}

	const double discriminant = b * b - a * c;

	if(discriminant < 0) return none;

	const double s = -b - std::copysign(std::sqrt(discriminant), b);
	// s = 0 only where B = 0 and A C = 0, so C = 0: a double root at 0.
	const double first = s / a;
	const double second = s != 0 ? c / s : first;
	const double high = std::max(first, second);
	const double low = std::min(first, second);

	return reached(high) ? high : (reached(low) ? low : none);
}

} // namespace

double gradientParameter(const GradientInfo& gradient, double x, double y) {
	const Matrix& m = gradient.transform;
	const double qx = double(m.xx) * x + double(m.xy) * y + double(m.x0);
	const double qy = double(m.yx) * x + double(m.yy) * y + double(m.y0);

	switch(gradient.type) {
	case GradientInfo::Type::Linear: return qx;
	case GradientInfo::Type::Radial:
	case GradientInfo::Type::AffineRadial: {
		const double inner = gradient.innerRadius;

		if(gradient.offCenter()) return twoCircleParameter(qx, qy, gradient.focalX, gradient.focalY, inner);

		return (std::hypot(qx, qy) - inner) / (1.0 - inner);
	}
	case GradientInfo::Type::Sweep: {
		double angle = std::atan2(qy, qx);

		if(angle < 0) angle += 2.0 * std::numbers::pi;

		return angle * std::sqrt(std::fabs(double(m.determinant()))) / (2.0 * std::numbers::pi);
	}
	}

	return 0;
}

Color sampleGradient(const Atlas& atlas, uint32_t gradientId, double x, double y) {
	if(!atlas.is_built()) throw std::logic_error("render::sampleGradient: the atlas is not built");

	if(gradientId == 0 || gradientId > atlas.gradients().size())
		throw std::out_of_range("render::sampleGradient: no gradient " + std::to_string(gradientId) + " in the atlas");

	const GradientInfo& gradient = atlas.gradients()[gradientId - 1];
	const double parameter = gradientParameter(gradient, x, y);

	if(std::isnan(parameter)) return {0, 0, 0, 0};

	const double t = spreadParameter(gradient.spread, parameter);
	// GL_LINEAR at u = (t * 255 + 0.5) / 256 lands on texel coordinate t * 255 exactly.
	const double texel = t * double(GRADIENT_RAMP_WIDTH - 1);
	const auto lo = static_cast<std::size_t>(std::floor(texel));
	const std::size_t hi = std::min<std::size_t>(lo + 1, GRADIENT_RAMP_WIDTH - 1);
	const double f = texel - double(lo);
	const std::vector<uint8_t>& bytes = atlas.getGradientTextureData().bytes;
	const std::size_t row = std::size_t(gradientId - 1) * GRADIENT_RAMP_WIDTH * 4;
	const auto channel = [&](std::size_t c) {
		const double a = bytes[row + lo * 4 + c], b = bytes[row + hi * 4 + c];
		return cv((a + (b - a) * f) / BYTE_MAX);
	};

	return {channel(0), channel(1), channel(2), channel(3)};
}

ColorGrid renderComposite(const Atlas& atlas, const CompositeShape& composite, const GridFrame& frame, Quality quality) {
	ColorGrid image{frame.width, frame.height, std::vector<Color>(std::size_t(frame.width) * frame.height, Color{0, 0, 0, 0})};

	for(const Layer& layer : composite.layers) {
		const Shape* shape = atlas.getShape(layer.key);

		if(!layer.visible || (shape && shape->empty())) continue;

		const Sampler sampler = decode(atlas, layer.key);
		const Shape& placed = sampler.shape();
		const double scale = layer.scale;
		const slug_t pixelsPerEm = cv(frame.pixelsPerEm * scale);
		const Color flat = premultiplied(layer.color);
		// Only the pixels the layer can reach: its frame square (which holds its curves) in the grid.
		const double x0 = double(layer.transform.x) + double(placed.frameX) * scale;
		const double y0 = double(layer.transform.y) + double(placed.frameY) * scale;
		const double side = double(placed.frameSize) * scale;
		const auto [col0, col1] = pixelSpan((x0 - frame.left) * frame.pixelsPerEm, (x0 + side - frame.left) * frame.pixelsPerEm, frame.width);
		const auto [row0, row1] = pixelSpan((frame.top - (y0 + side)) * frame.pixelsPerEm, (frame.top - y0) * frame.pixelsPerEm, frame.height);

		for(uint32_t row = row0; row < row1; row++) {
			for(uint32_t col = col0; col < col1; col++) {
				const double worldX = frame.left + (col + 0.5) / frame.pixelsPerEm;
				const double worldY = frame.top - (row + 0.5) / frame.pixelsPerEm;
				const double emX = (worldX - double(layer.transform.x)) / scale;
				const double emY = (worldY - double(layer.transform.y)) / scale;
				const slug_t coverage = (quality == Quality::Exact ? sampler.renderSampleExact(cv(emX), cv(emY), pixelsPerEm) :
					sampler.renderSampleBanded(cv(emX), cv(emY), pixelsPerEm)).fill;

				if(coverage <= 0) continue;

				const Color paint = layer.gradientId ? scaled(sampleGradient(atlas, layer.gradientId, emX, emY), layer.color.a) : flat;

				blendOver(image.at(row, col), scaled(paint, coverage));
			}
		}
	}

	return image;
}

} // namespace slughorn::render
