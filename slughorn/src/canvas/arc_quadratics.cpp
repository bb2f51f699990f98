#include "canvas/arc_quadratics.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace slughorn::canvas {

PathPoint arcPoint(double cx, double cy, double rx, double ry, double angle) {
	return {cx + rx * std::cos(angle), cy + ry * std::sin(angle)};
}

std::vector<ArcPiece> arcQuadratics(double cx, double cy, double rx, double ry, double startAngle, double sweep) {
	std::vector<ArcPiece> pieces;

	if(sweep == 0.0 || !std::isfinite(sweep)) return pieces;

	const double turn = 2.0 * std::numbers::pi;

	// More than a turn would retrace the ellipse: it is drawn once.
	sweep = std::clamp(sweep, -turn, turn);

	const auto n = static_cast<std::size_t>(std::ceil(std::fabs(sweep) / turn * ARC_SEGMENTS_PER_TURN - 1e-9));
	const std::size_t count = n == 0 ? 1 : n;
	const double step = sweep / static_cast<double>(count);
	// The tangents at both ends of a piece meet at this distance from the center (unit circle).
	const double reach = 1.0 / std::cos(0.5 * step);

	pieces.reserve(count);

	for(std::size_t i = 0; i < count; i++) {
		const double a0 = startAngle + step * static_cast<double>(i);
		const double middle = a0 + 0.5 * step;

		pieces.push_back({arcPoint(cx, cy, rx * reach, ry * reach, middle), arcPoint(cx, cy, rx, ry, a0 + step)});
	}

	return pieces;
}

} // namespace slughorn::canvas
