// Canvas gradients: authored through the CTM, registered for scale 1, rescaled for other scales.

#include <cmath>
#include <stdexcept>

#include "slughorn/canvas.hpp"

namespace slughorn::canvas {

namespace {

// Relative tolerance of the similarity test of a CTM (sweeps need one: their matrix's scale is
// their span).
constexpr double SIMILARITY_TOLERANCE = 1e-6;

// The baked-to-user-space inverse of the CTM, or a clear error.
Matrix inverseOf(const Matrix& ctm, const char* verb) {
	const std::optional<Matrix> inverse = ctm.inverse();

	if(!inverse) throw std::invalid_argument(std::string("Canvas::") + verb + ": the current transform is singular");

	return *inverse;
}

// A CTM's linear part as k * R(angle) (times a reflection when `reflected`), if it is one.
struct Similarity {
	double scale;
	double angle;
	bool reflected;
};

std::optional<Similarity> similarity(const Matrix& m) {
	const double det = double(m.xx) * m.yy - double(m.xy) * m.yx;
	const double k = std::sqrt(std::fabs(det));

	if(!(k > 0)) return std::nullopt;

	const bool reflected = det < 0;
	const double a = reflected ? double(m.xx) + m.yy : double(m.xx) - m.yy;
	const double b = reflected ? double(m.xy) - m.yx : double(m.xy) + m.yx;

	if(std::fabs(a) > SIMILARITY_TOLERANCE * k || std::fabs(b) > SIMILARITY_TOLERANCE * k) return std::nullopt;

	return Similarity{k, std::atan2(double(m.yx), double(m.xx)), reflected};
}

std::string withContext(const char* verb, const std::exception& e) {
	return std::string("Canvas::") + verb + ": " + e.what();
}

} // namespace

GradientHandle Canvas::createLinearGradient(slug_t x0, slug_t y0, slug_t x1, slug_t y1, std::vector<GradientStop> stops,
	GradientInfo::Spread spread) {
	GradientHandle handle;

	handle.info.type = GradientInfo::Type::Linear;
	handle.info.stops = std::move(stops);
	handle.info.spread = spread;

	try {
		handle.info.transform = buildLinearGradientMatrix(x0, y0, x1, y1) * inverseOf(_path.getTransform(), "createLinearGradient");
	} catch(const std::invalid_argument& e) {
		throw std::invalid_argument(withContext("createLinearGradient", e));
	}

	handle.id = _atlas.addGradient(handle.info);

	return handle;
}

GradientHandle Canvas::createRadialGradient(slug_t cx, slug_t cy, slug_t r0, slug_t r1, std::vector<GradientStop> stops,
	GradientInfo::Spread spread) {
	if(!std::isfinite(r0) || !std::isfinite(r1) || !(r1 > 0) || r0 < 0 || r0 >= r1) {
		throw std::invalid_argument("Canvas::createRadialGradient: radii (" + std::to_string(r0) + ", " +
			std::to_string(r1) + ") need 0 <= r0 < r1");
	}

	return createRadialGradient(cx, cy, r0, cx, cy, r1, std::move(stops), spread);
}

GradientHandle Canvas::createRadialGradient(slug_t x0, slug_t y0, slug_t r0, slug_t x1, slug_t y1, slug_t r1,
	std::vector<GradientStop> stops, GradientInfo::Spread spread) {
	if(!std::isfinite(r0) || !std::isfinite(r1) || !(r1 > 0) || r0 < 0) {
		throw std::invalid_argument("Canvas::createRadialGradient: radii (" + std::to_string(r0) + ", " +
			std::to_string(r1) + ") need r0 >= 0 and r1 > 0");
	}

	const Matrix ctm = _path.getTransform();
	GradientHandle handle;

	handle.info.type = similarity(ctm) ? GradientInfo::Type::Radial : GradientInfo::Type::AffineRadial;
	handle.info.stops = std::move(stops);
	handle.info.innerRadius = cv(double(r0) / double(r1));
	// The start circle in the end circle's units, where the end circle is the unit circle.
	handle.info.focalX = cv((double(x0) - double(x1)) / double(r1));
	handle.info.focalY = cv((double(y0) - double(y1)) / double(r1));
	handle.info.spread = spread;

	try {
		handle.info.transform = buildRadialGradientMatrix(x1, y1, r1) * inverseOf(ctm, "createRadialGradient");
	} catch(const std::invalid_argument& e) {
		throw std::invalid_argument(withContext("createRadialGradient", e));
	}

	handle.id = _atlas.addGradient(handle.info);

	return handle;
}

GradientHandle Canvas::createSweepGradient(slug_t cx, slug_t cy, double startAngle, double endAngle,
	std::vector<GradientStop> stops, GradientInfo::Spread spread) {
	const std::optional<Similarity> s = similarity(_path.getTransform());

	if(!s) {
		throw std::invalid_argument(
			"Canvas::createSweepGradient: the current transform is singular or not a similarity (rotation, uniform "
			"scale, reflection)");
	}

	const PathPoint center = _path._ctm.apply(cx, cy);
	GradientHandle handle;

	handle.info.type = GradientInfo::Type::Sweep;
	handle.info.stops = std::move(stops);
	handle.info.spread = spread;
	handle.sweepCenterX = center.x;
	handle.sweepCenterY = center.y;
	// A reflection reverses angles.
	handle.sweepStart = s->reflected ? s->angle - startAngle : s->angle + startAngle;
	handle.sweepSpan = s->reflected ? startAngle - endAngle : endAngle - startAngle;

	try {
		handle.info.transform = buildSweepGradientMatrix(cv(center.x), cv(center.y), cv(handle.sweepStart), cv(handle.sweepSpan));
	} catch(const std::invalid_argument& e) {
		throw std::invalid_argument(withContext("createSweepGradient", e));
	}

	handle.id = _atlas.addGradient(handle.info);

	return handle;
}

uint32_t Canvas::gradientFor(const GradientHandle& gradient, slug_t scale, const Transform& origin) {
	if(scale == 1 && origin.x == 0 && origin.y == 0 && gradient.id != 0) return gradient.id;

	if(!std::isfinite(scale) || !(scale > 0))
		throw std::invalid_argument("Canvas: the scale " + std::to_string(scale) + " must be finite and > 0");

	GradientInfo info = gradient.info;

	if(info.type == GradientInfo::Type::Sweep) {
		info.transform = buildSweepGradientMatrix(cv(gradient.sweepCenterX * scale), cv(gradient.sweepCenterY * scale),
			cv(gradient.sweepStart), cv(gradient.sweepSpan));
	}

	else info.transform = gradient.info.transform * Matrix::scaling(cv(1.0 / double(scale)), cv(1.0 / double(scale)));

	// Baked em = authoring * scale - origin: undo the shift first.
	info.transform = info.transform * Matrix::translation(origin.x, origin.y);

	return _atlas.addGradient(std::move(info));
}

} // namespace slughorn::canvas
