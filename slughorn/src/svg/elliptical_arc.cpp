// Elliptical arcs: endpoint form -> center form -> the Canvas's quadratic arc pieces, rotated.

#include "svg/elliptical_arc.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "canvas/arc_quadratics.hpp"

namespace slughorn::svg {

namespace {

constexpr double TURN = 2 * std::numbers::pi;

// The signed angle from (ux, uy) to (vx, vy).
double angleBetween(double ux, double uy, double vx, double vy) {
	return std::atan2(ux * vy - uy * vx, ux * vx + uy * vy);
}

} // namespace

void appendEllipticalArc(canvas::Path& path, double x0, double y0, double rx, double ry, double rotation,
	bool largeArc, bool sweep, double x, double y) {
	if(x0 == x && y0 == y) return;

	rx = std::fabs(rx);
	ry = std::fabs(ry);

	if(rx == 0 || ry == 0) {
		path.lineTo(cv(x), cv(y));
		return;
	}

	const double phi = std::fmod(rotation, 360.0) * std::numbers::pi / 180;
	const double cosPhi = std::cos(phi);
	const double sinPhi = std::sin(phi);
	// F.6.5.1: the start point in the ellipse's frame, relative to the chord's middle.
	const double dx = (x0 - x) / 2;
	const double dy = (y0 - y) / 2;
	const double x1 = cosPhi * dx + sinPhi * dy;
	const double y1 = -sinPhi * dx + cosPhi * dy;
	// F.6.6.2: radii too small for the chord grow until the arc just fits.
	const double lambda = (x1 * x1) / (rx * rx) + (y1 * y1) / (ry * ry);

	if(lambda > 1) {
		rx *= std::sqrt(lambda);
		ry *= std::sqrt(lambda);
	}

	// F.6.5.2: the center in the ellipse's frame.
	const double rx2 = rx * rx;
	const double ry2 = ry * ry;
	const double denominator = rx2 * y1 * y1 + ry2 * x1 * x1;
	const double numerator = rx2 * ry2 - denominator;
	const double root = denominator > 0 ? std::sqrt(std::max(0.0, numerator / denominator)) : 0.0;
	const double coefficient = largeArc == sweep ? -root : root;
	const double cxp = coefficient * rx * y1 / ry;
	const double cyp = -coefficient * ry * x1 / rx;
	// F.6.5.3: the center in user space.
	const double cx = cosPhi * cxp - sinPhi * cyp + (x0 + x) / 2;
	const double cy = sinPhi * cxp + cosPhi * cyp + (y0 + y) / 2;
	// F.6.5.5-6: the start angle and the sweep, signed by the sweep flag.
	const double ux = (x1 - cxp) / rx;
	const double uy = (y1 - cyp) / ry;
	const double vx = (-x1 - cxp) / rx;
	const double vy = (-y1 - cyp) / ry;
	const double start = angleBetween(1, 0, ux, uy);
	double span = angleBetween(ux, uy, vx, vy);

	if(!sweep && span > 0) span -= TURN;
	if(sweep && span < 0) span += TURN;

	const std::vector<canvas::ArcPiece> pieces = canvas::arcQuadratics(0, 0, rx, ry, start, span);
	const auto place = [&](const canvas::PathPoint& p) {
		return canvas::PathPoint{cx + cosPhi * p.x - sinPhi * p.y, cy + sinPhi * p.x + cosPhi * p.y};
	};

	for(std::size_t i = 0; i < pieces.size(); i++) {
		const canvas::PathPoint control = place(pieces[i].control);
		// The last piece ends exactly at the given end point (relative commands continue there).
		const canvas::PathPoint end = i + 1 == pieces.size() ? canvas::PathPoint{x, y} : place(pieces[i].end);

		path.quadTo(cv(control.x), cv(control.y), cv(end.x), cv(end.y));
	}
}

} // namespace slughorn::svg
