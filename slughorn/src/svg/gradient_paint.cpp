// Gradients: the href chain walked once per use (attributes the element lacks come from the
// element it references), then geometry resolved against the units and handed to the Canvas.

#include "svg/gradient_paint.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "atlas/gradient_ramp.hpp"
#include "svg/length_value.hpp"
#include "svg/style_cascade.hpp"
#include "svg/transform_list.hpp"

namespace slughorn::svg {

namespace {

// Longest href chain followed (a longer one is a cycle or an attack).
constexpr int MAX_HREF_DEPTH = 32;

const char* const LINEAR_GEOMETRY[] = {"x1", "y1", "x2", "y2"};
const char* const RADIAL_GEOMETRY[] = {"cx", "cy", "r", "fx", "fy", "fr"};

std::string hrefOf(const pugi::xml_node& node) {
	const char* href = node.attribute("href").value();

	if(!*href) href = node.attribute("xlink:href").value();

	return href;
}

std::vector<GradientStop> stopsOf(const pugi::xml_node& node, const StyleSheet& sheet, std::vector<std::string>& problems) {
	std::vector<GradientStop> stops;
	double previous = 0;

	for(const pugi::xml_node& stop : node.children("stop")) {
		const std::optional<double> offset = parseFraction(stop.attribute("offset").value());

		if(!offset && *stop.attribute("offset").value())
			problems.push_back(std::string("stop: malformed offset '") + stop.attribute("offset").value() + "'");

		// Offsets clamp to [0, 1] and never decrease (SVG).
		previous = std::max(previous, std::clamp(offset.value_or(0), 0.0, 1.0));

		const ComputedStyle style = computeStyle(ComputedStyle(), specifiedProperties(stop, sheet), 0, problems);
		Color color = style.stopColor;

		color.a = cv(double(color.a) * style.stopOpacity);
		stops.push_back({cv(previous), color});
	}

	return stops;
}

// SVG renderers (librsvg, through cairo) blend neighbouring stops as straight colors, the atlas
// ramp as premultiplied ones: the same wherever the two stops' opacities agree. Between stops whose
// opacities differ, stops are added at every ramp texel (GRADIENT_RAMP_WIDTH - 1 steps over [0, 1])
// with the straight blend, so that the ramp holds it; between texels it is linear in premultiplied
// space, within a texel's step of the straight blend.
std::vector<GradientStop> withStraightBlends(const std::vector<GradientStop>& stops) {
	constexpr double STEPS = double(GRADIENT_RAMP_WIDTH - 1);
	std::vector<GradientStop> out;

	for(std::size_t i = 0; i < stops.size(); i++) {
		out.push_back(stops[i]);

		if(i + 1 == stops.size() || stops[i].color.a == stops[i + 1].color.a) continue;

		const GradientStop& a = stops[i];
		const GradientStop& b = stops[i + 1];

		for(double step = std::floor(double(a.t) * STEPS) + 1; step < double(b.t) * STEPS; step++) {
			const double f = (step / STEPS - double(a.t)) / (double(b.t) - double(a.t));
			const auto blend = [f](slug_t x, slug_t y) { return cv(double(x) + (double(y) - double(x)) * f); };

			out.push_back({cv(step / STEPS), {blend(a.color.r, b.color.r), blend(a.color.g, b.color.g), blend(a.color.b, b.color.b),
				blend(a.color.a, b.color.a)}});
		}
	}

	return out;
}

// A geometry value in the gradient's units: a fraction of the box, or user units.
double resolve(const GradientDefinition& g, const char* name, const char* fallback, double percentBase,
	std::vector<std::string>& problems) {
	const auto it = g.geometry.find(name);
	const std::string text = it == g.geometry.end() ? fallback : it->second;
	const std::optional<double> v = g.userSpace ? parseLength(text, percentBase) : parseFraction(text);

	if(!v) {
		problems.push_back(std::string("malformed gradient ") + name + " '" + text + "'");
		return parseFraction(fallback).value_or(0) * (g.userSpace ? percentBase : 1);
	}

	return *v;
}

GradientPaint solid(const GradientDefinition& g) {
	GradientPaint paint;

	paint.kind = GradientPaint::Kind::Solid;
	paint.color = g.stops.back().color;

	return paint;
}

} // namespace

GradientDefinition resolveGradient(const pugi::xml_node& node, const ElementIds& ids, const StyleSheet& sheet,
	std::vector<std::string>& problems) {
	GradientDefinition g;
	bool haveUnits = false, haveTransform = false, haveSpread = false, haveStops = false;
	std::set<const void*> seen;
	pugi::xml_node at = node;

	g.radial = std::string_view(node.name()) == "radialGradient";

	for(int depth = 0; at; depth++) {
		if(!seen.insert(at.internal_object()).second || depth == MAX_HREF_DEPTH) {
			problems.push_back("gradient href chain is cyclic or longer than " + std::to_string(MAX_HREF_DEPTH));
			break;
		}

		const bool sameType = std::string_view(at.name()) == node.name();

		if(sameType) {
			const auto copyGeometry = [&](const char* const* begin, const char* const* end) {
				for(const char* const* name = begin; name != end; name++) {
					const pugi::xml_attribute a = at.attribute(*name);

					if(a && !g.geometry.count(*name)) g.geometry[*name] = a.value();
				}
			};

			if(g.radial) copyGeometry(std::begin(RADIAL_GEOMETRY), std::end(RADIAL_GEOMETRY));
			else copyGeometry(std::begin(LINEAR_GEOMETRY), std::end(LINEAR_GEOMETRY));
		}

		if(!haveUnits && at.attribute("gradientUnits")) {
			haveUnits = true;
			g.userSpace = std::string_view(at.attribute("gradientUnits").value()) == "userSpaceOnUse";
		}

		if(!haveTransform && at.attribute("gradientTransform")) {
			haveTransform = true;

			const std::optional<Affine> t = parseTransformList(at.attribute("gradientTransform").value());

			if(t) g.transform = *t;
			else problems.push_back(std::string("malformed gradientTransform '") + at.attribute("gradientTransform").value() + "'");
		}

		if(!haveSpread && at.attribute("spreadMethod")) {
			const std::string_view spread = at.attribute("spreadMethod").value();

			haveSpread = true;

			if(spread == "reflect") g.spread = GradientInfo::Spread::Reflect;
			else if(spread == "repeat") g.spread = GradientInfo::Spread::Repeat;
			else if(spread != "pad") problems.push_back("spreadMethod '" + std::string(spread) + "' is not pad, reflect or repeat; drawn as pad");
		}

		if(!haveStops && at.child("stop")) {
			haveStops = true;
			g.stops = withStraightBlends(stopsOf(at, sheet, problems));
		}

		const std::string href = hrefOf(at);

		if(href.empty()) break;

		const auto target = href.front() == '#' ? ids.find(href.substr(1)) : ids.end();
		const std::string_view targetName = target == ids.end() ? "" : target->second.name();

		if(targetName != "linearGradient" && targetName != "radialGradient") {
			problems.push_back("gradient href '" + href + "' names no gradient");
			break;
		}

		at = target->second;
	}

	return g;
}

GradientPaint gradientPaint(canvas::Canvas& canvas, const GradientDefinition& g, const BoundingBox& box,
	const Affine& ctm, double viewportWidth, double viewportHeight, std::vector<std::string>& problems) {
	if(g.stops.empty()) return {};
	if(g.stops.size() == 1) return solid(g);

	Affine toEm = ctm;

	if(!g.userSpace) {
		if(!(box.width > 0) || !(box.height > 0)) return {};

		toEm = toEm * Affine{box.width, 0, 0, box.height, box.x, box.y};
	}

	toEm = toEm * g.transform;

	const double diagonal = std::sqrt((viewportWidth * viewportWidth + viewportHeight * viewportHeight) / 2);

	canvas.setTransform(toEm.toMatrix());

	try {
		GradientPaint paint;

		paint.kind = GradientPaint::Kind::Gradient;

		if(!g.radial) {
			const double x1 = resolve(g, "x1", "0%", viewportWidth, problems);
			const double y1 = resolve(g, "y1", "0%", viewportHeight, problems);
			const double x2 = resolve(g, "x2", "100%", viewportWidth, problems);
			const double y2 = resolve(g, "y2", "0%", viewportHeight, problems);

			if(x1 == x2 && y1 == y2) return solid(g);

			paint.handle = canvas.createLinearGradient(cv(x1), cv(y1), cv(x2), cv(y2), g.stops, g.spread);
			return paint;
		}

		const double cx = resolve(g, "cx", "50%", viewportWidth, problems);
		const double cy = resolve(g, "cy", "50%", viewportHeight, problems);
		const double r = resolve(g, "r", "50%", diagonal, problems);
		double fr = resolve(g, "fr", "0%", diagonal, problems);
		// The focal point defaults to the center (SVG); outside the end circle it makes a cone, as
		// SVG 2 and the canvas draw it (and librsvg).
		const double fx = g.geometry.count("fx") ? resolve(g, "fx", "50%", viewportWidth, problems) : cx;
		const double fy = g.geometry.count("fy") ? resolve(g, "fy", "50%", viewportHeight, problems) : cy;

		if(!(r > 0)) return solid(g);

		if(fr < 0) {
			problems.push_back("fr is negative; drawn as 0");
			fr = 0;
		}

		paint.handle = canvas.createRadialGradient(cv(fx), cv(fy), cv(fr), cv(cx), cv(cy), cv(r), g.stops, g.spread);
		return paint;
	} catch(const std::invalid_argument& e) {
		problems.push_back(std::string("gradient not drawn: ") + e.what());
		return {};
	}
}

} // namespace slughorn::svg
