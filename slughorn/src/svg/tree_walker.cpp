// The walk: per element the cascade, then its transform, then its content; shapes become layers.

#include "svg/tree_walker.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>
#include <string_view>
#include <unordered_map>

#include "svg/dash_pattern.hpp"
#include "svg/length_value.hpp"
#include "svg/path_data.hpp"
#include "svg/path_replay.hpp"
#include "svg/shape_paths.hpp"
#include "svg/transform_list.hpp"
#include "svg/viewport.hpp"

namespace slughorn::svg {

namespace {

// Longest chain of <use> inside <use> followed.
constexpr int MAX_USE_DEPTH = 32;

// Elements that are never drawn where they stand (definitions and metadata).
const std::set<std::string_view> NOT_RENDERED = {"defs", "symbol", "linearGradient", "radialGradient", "style",
	"title", "desc", "metadata", "clipPath", "mask", "pattern", "marker", "filter", "stop", "script"};

// Elements drawn like groups.
const std::set<std::string_view> GROUPS = {"g", "a"};

// Attributes every element may carry without effect on its outline.
const std::set<std::string_view> GENERAL_ATTRIBUTES = {"id", "class", "style", "transform", "lang", "tabindex",
	"version", "baseProfile", "requiredExtensions", "systemLanguage", "focusable", "role"};

// Geometry attributes by element.
const std::unordered_map<std::string_view, std::set<std::string_view>> ELEMENT_ATTRIBUTES = {
	{"svg", {"x", "y", "width", "height", "viewBox", "preserveAspectRatio", "zoomAndPan", "contentScriptType",
				"contentStyleType"}},
	{"path", {"d"}},
	{"rect", {"x", "y", "width", "height", "rx", "ry"}},
	{"circle", {"cx", "cy", "r"}},
	{"ellipse", {"cx", "cy", "rx", "ry"}},
	{"line", {"x1", "y1", "x2", "y2"}},
	{"polyline", {"points"}},
	{"polygon", {"points"}},
	{"use", {"href", "x", "y", "width", "height"}},
	{"g", {}},
	{"a", {"href", "target"}},
	{"symbol", {"viewBox", "preserveAspectRatio", "x", "y", "width", "height", "refX", "refY"}},
};

std::string hrefOf(const pugi::xml_node& node) {
	const char* href = node.attribute("href").value();

	if(!*href) href = node.attribute("xlink:href").value();

	return href;
}

// The tight user-space box of a path's fill curves (quadratics, so exact extrema).
BoundingBox boundingBox(const canvas::Path& path) {
	const Curves curves = path.toCurves();
	double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
	const auto include = [&](double x, double y) {
		x0 = std::min(x0, x);
		y0 = std::min(y0, y);
		x1 = std::max(x1, x);
		y1 = std::max(y1, y);
	};
	const auto extremum = [](double a, double b, double c) -> std::optional<double> {
		const double d = a - 2 * b + c;

		if(d == 0) return std::nullopt;

		const double t = (a - b) / d;

		if(!(t > 0 && t < 1)) return std::nullopt;

		return (1 - t) * (1 - t) * a + 2 * t * (1 - t) * b + t * t * c;
	};

	for(const Curve& c : curves) {
		include(c.x1, c.y1);
		include(c.x3, c.y3);

		if(const auto x = extremum(c.x1, c.x2, c.x3)) include(*x, c.y1);
		if(const auto y = extremum(c.y1, c.y2, c.y3)) include(c.x1, *y);
	}

	if(curves.empty()) return {};

	return {x0, y0, x1 - x0, y1 - y0};
}

} // namespace

void Reporter::warn(const pugi::xml_node& node, const std::string& what) const {
	std::string where = file + ":" + std::to_string(lines.lineOf(node.offset_debug())) + ": <" + node.name() + ">";
	const char* id = node.attribute("id").value();

	if(*id) where += std::string(" id='") + id + "'";

	warnings.push_back(where + ": " + what);
}

TreeWalker::TreeWalker(canvas::Canvas& canvas, const ElementIds& ids, const StyleSheet& sheet,
	const Reporter& reporter, double viewportWidth, double viewportHeight)
	: _canvas(canvas), _ids(ids), _sheet(sheet), _reporter(reporter), _viewportWidth(viewportWidth),
	  _viewportHeight(viewportHeight) {}

void TreeWalker::drawRoot(const pugi::xml_node& svg, const Affine& ctm) {
	State state;

	state.ctm = ctm;
	draw(svg, state);
}

bool TreeWalker::overBudget(const pugi::xml_node& node) {
	if(++_visits <= MAX_VISITS && _layers.size() < MAX_LAYERS) return false;

	if(!_budgetReported) {
		_reporter.warn(node, "the document expands to more than " + std::to_string(MAX_VISITS) + " elements or " +
			std::to_string(MAX_LAYERS) + " layers; the rest is not drawn");
		_budgetReported = true;
	}

	return true;
}

void TreeWalker::reportAttributes(const pugi::xml_node& node) const {
	const auto known = ELEMENT_ATTRIBUTES.find(node.name());

	for(const pugi::xml_attribute& a : node.attributes()) {
		const std::string_view name = a.name();

		// Namespaced attributes (xmlns, xml:, editors' own) are not SVG's; xlink:href is href.
		if(name.find(':') != std::string_view::npos || name == "xmlns" || GENERAL_ATTRIBUTES.count(name)) continue;
		if(isProperty(std::string(name))) continue;
		if(known != ELEMENT_ATTRIBUTES.end() && known->second.count(name)) continue;

		_reporter.warn(node, "unsupported attribute '" + std::string(name) + "' ignored");
	}
}

void TreeWalker::draw(const pugi::xml_node& node, const State& parent) {
	if(node.type() != pugi::node_element || overBudget(node)) return;

	const std::string_view name = node.name();

	// Elements of other namespaces (editors' metadata) are not SVG.
	if(name.find(':') != std::string_view::npos || NOT_RENDERED.count(name)) return;

	if(!GROUPS.count(name) && !isBasicShape(name) && name != "path" && name != "use" && name != "svg") {
		_reporter.warn(node, "unsupported element; skipped");
		return;
	}

	std::vector<std::string> problems;
	State state = parent;

	state.style = computeStyle(parent.style, specifiedProperties(node, _sheet),
		std::sqrt((_viewportWidth * _viewportWidth + _viewportHeight * _viewportHeight) / 2), problems);

	for(const std::string& p : problems) _reporter.warn(node, p + " ignored");

	if(!state.style.displayed) return;

	for(const std::string& r : state.style.unsupportedReferences) _reporter.warn(node, r + " is not supported; ignored");

	reportAttributes(node);

	if(const pugi::xml_attribute t = node.attribute("transform")) {
		const std::optional<Affine> m = parseTransformList(t.value());

		if(m) state.ctm = state.ctm * *m;
		else _reporter.warn(node, std::string("malformed transform '") + t.value() + "' ignored");
	}

	state.opacity *= state.style.opacity;

	const std::size_t first = _layers.size();

	drawContent(node, state);

	const std::size_t drawn = _layers.size() - first;

	if(state.style.opacity < 1 && drawn > 1) {
		_reporter.warn(node, "opacity applies to each of its " + std::to_string(drawn) +
			" layers (exact only where they do not overlap)");
	}

	const char* id = node.attribute("id").value();

	if(*id && drawn > 0 && !state.instanced) _elements.push_back({id, first, _layers.size()});
}

void TreeWalker::drawChildren(const pugi::xml_node& node, const State& state) {
	for(const pugi::xml_node& child : node.children()) draw(child, state);
}

void TreeWalker::drawContent(const pugi::xml_node& node, const State& state) {
	const std::string_view name = node.name();

	if(GROUPS.count(name)) return drawChildren(node, state);
	if(name == "use") return drawUse(node, state);

	if(name == "svg") {
		State inner = state;

		// A nested viewport: placed at (x, y), its viewBox fitted into width x height.
		if(node.parent().type() == pugi::node_element) {
			const double x = parseLength(node.attribute("x").value(), _viewportWidth).value_or(0);
			const double y = parseLength(node.attribute("y").value(), _viewportHeight).value_or(0);
			const double w = parseLength(node.attribute("width").value(), _viewportWidth).value_or(_viewportWidth);
			const double h = parseLength(node.attribute("height").value(), _viewportHeight).value_or(_viewportHeight);

			inner.ctm = inner.ctm * Affine::translation(x, y);

			if(const std::optional<ViewBox> box = parseViewBox(node.attribute("viewBox").value())) {
				const std::optional<Affine> fit = viewBoxTransform(*box, w, h, node.attribute("preserveAspectRatio").value());

				if(fit) inner.ctm = inner.ctm * *fit;
			}

			_reporter.warn(node, "a nested <svg> is drawn without clipping to its viewport");
		}

		return drawChildren(node, inner);
	}

	// Coordinates that overflow float (1e39, say) are refused by the Path and the Atlas.
	try {
		canvas::Path user;

		if(name == "path") {
			const std::optional<PathDataError> error = parsePathData(node.attribute("d").value(), user);

			if(error) {
				_reporter.warn(node, "path data error at offset " + std::to_string(error->offset) + ": " + error->message +
					"; drawn up to there");
			}
		} else {
			ShapeInput input;

			input.attribute = [&node](const char* attribute) -> std::optional<std::string_view> {
				const pugi::xml_attribute a = node.attribute(attribute);

				return a ? std::optional<std::string_view>(a.value()) : std::nullopt;
			};
			input.viewportWidth = _viewportWidth;
			input.viewportHeight = _viewportHeight;

			if(const std::optional<std::string> error = shapePath(name, input, user)) _reporter.warn(node, *error);
		}

		if(state.style.visible && !user.empty()) paint(node, user, state);
	} catch(const std::invalid_argument& e) {
		_reporter.warn(node, std::string("not drawn: ") + e.what());
	}
}

void TreeWalker::drawUse(const pugi::xml_node& node, const State& state) {
	const std::string href = hrefOf(node);
	const auto target = !href.empty() && href.front() == '#' ? _ids.find(href.substr(1)) : _ids.end();

	if(target == _ids.end()) {
		_reporter.warn(node, "href '" + href + "' names no element; nothing drawn");
		return;
	}

	const pugi::xml_node& referenced = target->second;

	// A reference to an ancestor (or to a use being expanded) would draw itself forever.
	bool cyclic = std::find(_activeUses.begin(), _activeUses.end(), referenced.internal_object()) != _activeUses.end();

	for(pugi::xml_node up = node; up && !cyclic; up = up.parent()) cyclic = up == referenced;

	if(cyclic || state.useDepth >= MAX_USE_DEPTH) {
		_reporter.warn(node, "href '" + href + "' refers to itself or nests too deep; nothing drawn");
		return;
	}

	State inner = state;

	inner.useDepth++;
	inner.instanced = true;

	const double x = parseLength(node.attribute("x").value(), _viewportWidth).value_or(0);
	const double y = parseLength(node.attribute("y").value(), _viewportHeight).value_or(0);

	inner.ctm = inner.ctm * Affine::translation(x, y);
	_activeUses.push_back(referenced.internal_object());

	if(std::string_view(referenced.name()) == "symbol") {
		// A symbol draws as a group whose viewBox fits the use's width x height (default 100%).
		std::vector<std::string> problems;
		State symbol = inner;

		symbol.style = computeStyle(inner.style, specifiedProperties(referenced, _sheet), 1, problems);

		for(const std::string& p : problems) _reporter.warn(referenced, p + " ignored");

		const double w = parseLength(node.attribute("width").value(), _viewportWidth).value_or(_viewportWidth);
		const double h = parseLength(node.attribute("height").value(), _viewportHeight).value_or(_viewportHeight);

		if(const std::optional<ViewBox> box = parseViewBox(referenced.attribute("viewBox").value())) {
			const std::optional<Affine> fit = viewBoxTransform(*box, w, h, referenced.attribute("preserveAspectRatio").value());

			if(fit) symbol.ctm = symbol.ctm * *fit;
		}

		symbol.opacity *= symbol.style.opacity;

		if(symbol.style.displayed) drawChildren(referenced, symbol);
	} else {
		draw(referenced, inner);
	}

	_activeUses.pop_back();
}

void TreeWalker::paint(const pugi::xml_node& node, const canvas::Path& user, const State& state) {
	const ComputedStyle& style = state.style;
	const BoundingBox box = boundingBox(user);

	// A line encloses nothing: SVG never fills it.
	if(style.fill.kind != Paint::Kind::None && std::string_view(node.name()) != "line")
		commit(node, user, style.fillRule, style.fill, style.fillOpacity * state.opacity, box, state);

	if(style.stroke.kind == Paint::Kind::None || !(style.strokeWidth > 0)) return;

	canvas::Path outline = user;

	if(!style.dashArray.empty()) {
		std::string problem;
		std::optional<canvas::Path> dashes = dashPath(user, style.dashArray, style.dashOffset, problem);

		if(!problem.empty()) _reporter.warn(node, problem);
		if(dashes) outline = std::move(*dashes);
	}

	outline.setLineCap(style.lineCap);
	outline.setLineJoin(style.lineJoin);
	outline.setMiterLimit(cv(style.miterLimit));

	if(outline.strokePath(cv(style.strokeWidth)))
		commit(node, outline, FillRule::NonZero, style.stroke, style.strokeOpacity * state.opacity, box, state);
}

void TreeWalker::commit(const pugi::xml_node& node, const canvas::Path& userOutline, FillRule rule,
	const Paint& paintSpec, double alpha, const BoundingBox& box, const State& state) {
	GradientPaint paint;

	if(paintSpec.kind == Paint::Kind::Url) {
		const auto target = _ids.find(paintSpec.url);
		const std::string_view name = target == _ids.end() ? "" : target->second.name();

		if(name == "linearGradient" || name == "radialGradient") {
			std::vector<std::string> problems;
			const GradientDefinition g = resolveGradient(target->second, _ids, _sheet, problems);

			paint = gradientPaint(_canvas, g, box, state.ctm, _viewportWidth, _viewportHeight, problems);

			for(const std::string& p : problems) _reporter.warn(node, "paint 'url(#" + paintSpec.url + ")': " + p);
		} else {
			if(!paintSpec.hasFallback) {
				_reporter.warn(node, "paint 'url(#" + paintSpec.url + ")' names no gradient" +
					(name.empty() ? "" : " (<" + std::string(name) + "> is not supported)") + "; not painted");
			}

			if(const std::optional<Color> c = solidColor(paintSpec.fallback, paintSpec.fallbackColor, state.style)) {
				paint.kind = GradientPaint::Kind::Solid;
				paint.color = *c;
			}
		}
	} else if(const std::optional<Color> c = solidColor(paintSpec.kind, paintSpec.color, state.style)) {
		paint.kind = GradientPaint::Kind::Solid;
		paint.color = *c;
	}

	if(paint.kind == GradientPaint::Kind::None) return;

	const canvas::Path em = transformedPath(userOutline, state.ctm);

	_canvas.setFillRule(rule);

	try {
		Layer layer = paint.kind == GradientPaint::Kind::Gradient ? _canvas.fillGradient(em, paint.handle)
																 : _canvas.fill(em, paint.color);

		layer.color.a = cv(double(layer.color.a) * alpha);

		if(layer.color.a > 0) _layers.push_back(layer);
	} catch(const std::logic_error&) {
		// Geometry without area after all (zero-length segments only): nothing to draw.
	}
}

} // namespace slughorn::svg
