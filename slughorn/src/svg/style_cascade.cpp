// The cascade in four passes (attributes, sheet, style attribute, important), then one computed
// value per property.

#include "svg/style_cascade.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "svg/color_value.hpp"
#include "svg/length_value.hpp"
#include "svg/number_scanner.hpp"

namespace slughorn::svg {

namespace {

// The properties computeStyle() applies.
const std::set<std::string> SUPPORTED = {"fill", "fill-opacity", "fill-rule", "stroke", "stroke-width",
	"stroke-opacity", "stroke-linecap", "stroke-linejoin", "stroke-miterlimit", "stroke-dasharray",
	"stroke-dashoffset", "color", "visibility", "display", "opacity", "stop-color", "stop-opacity", "clip-path",
	"mask", "filter", "marker", "marker-start", "marker-mid", "marker-end"};

// Properties that change nothing a filled-and-stroked outline shows (text, rendering hints,
// interpolation spaces): accepted silently.
const std::set<std::string> WITHOUT_EFFECT = {"font", "font-family", "font-size", "font-style", "font-variant",
	"font-weight", "font-stretch", "font-size-adjust", "font-feature-settings", "font-variation-settings",
	"font-kerning", "line-height", "letter-spacing", "word-spacing", "text-anchor", "text-align",
	"text-decoration", "text-indent", "text-transform", "text-orientation", "writing-mode", "direction",
	"unicode-bidi", "baseline-shift", "dominant-baseline", "alignment-baseline", "white-space", "overflow",
	"clip-rule", "color-interpolation", "color-interpolation-filters", "color-rendering", "shape-rendering",
	"text-rendering", "image-rendering", "enable-background", "isolation", "mix-blend-mode", "paint-order", "vector-effect", "solid-color", "solid-opacity",
	"flood-color", "flood-opacity", "lighting-color", "inline-size", "shape-inside", "shape-padding",
	"shape-margin", "cursor", "pointer-events", "mask-type", "block-progression", "font-variant-ligatures",
	"font-variant-position", "font-variant-caps", "font-variant-numeric", "font-variant-alternates",
	"font-variant-east-asian", "text-decoration-line", "text-decoration-style", "text-decoration-color",
	"-inkscape-font-specification"};

std::string lower(std::string_view s) {
	std::string out(s);

	for(char& c : out) c = (c >= 'A' && c <= 'Z') ? char(c - 'A' + 'a') : c;

	return out;
}

double clamp01(double v) {
	return std::clamp(v, 0.0, 1.0);
}

std::optional<Paint> parsePaint(std::string_view text) {
	text = trim(text);

	const std::string word = lower(text);
	Paint paint;

	if(word == "none") return paint;

	if(word == "currentcolor") {
		paint.kind = Paint::Kind::CurrentColor;
		return paint;
	}

	if(word.rfind("url(", 0) == 0) {
		const std::size_t close = text.find(')');

		if(close == std::string_view::npos) return std::nullopt;

		std::string_view target = trim(text.substr(4, close - 4));

		if(target.size() >= 2 && (target.front() == '"' || target.front() == '\'')) target = target.substr(1, target.size() - 2);
		if(target.empty() || target.front() != '#') return std::nullopt;

		paint.kind = Paint::Kind::Url;
		paint.url = std::string(target.substr(1));

		const std::string_view rest = trim(text.substr(close + 1));

		if(!rest.empty()) {
			const std::optional<Paint> fallback = parsePaint(rest);

			if(!fallback || fallback->kind == Paint::Kind::Url) return std::nullopt;

			paint.fallback = fallback->kind;
			paint.hasFallback = true;
			paint.fallbackColor = fallback->color;
		}

		return paint;
	}

	const std::optional<Color> color = parseColor(text);

	if(!color) return std::nullopt;

	paint.kind = Paint::Kind::Color;
	paint.color = *color;

	return paint;
}

// A comma/space separated list of non-negative lengths; "none" is empty.
std::optional<std::vector<double>> parseDashArray(std::string_view text, double percentBase) {
	std::vector<double> out;

	if(lower(trim(text)) == "none") return out;

	NumberScanner scan(text);

	scan.skipSpaces();

	while(!scan.atEnd()) {
		const std::size_t start = scan.position();

		while(!scan.atEnd() && scan.peek() != ',' && !isSpace(scan.peek())) scan.advance();

		const std::optional<double> v = parseLength(text.substr(start, scan.position() - start), percentBase);

		if(!v || *v < 0) return std::nullopt;

		out.push_back(*v);
		scan.skipSeparators();
	}

	return out;
}

} // namespace

bool isProperty(const std::string& name) {
	return SUPPORTED.count(name) != 0 || WITHOUT_EFFECT.count(name) != 0;
}

PropertyMap specifiedProperties(const pugi::xml_node& node, const StyleSheet& sheet) {
	PropertyMap out;

	for(const pugi::xml_attribute& a : node.attributes()) {
		const std::string name = a.name();

		if(isProperty(name)) out[name] = trim(a.value());
	}

	std::vector<Declaration> important;
	const auto apply = [&](const std::vector<Declaration>& declarations) {
		for(const Declaration& d : declarations) {
			if(d.important) important.push_back(d);
			else out[d.name] = d.value;
		}
	};

	if(!sheet.empty()) {
		const char* classList = node.attribute("class").value();

		for(const StyleRule* rule : sheet.matching(node.name(), node.attribute("id").value(), classList)) apply(rule->declarations);
	}

	apply(parseDeclarations(node.attribute("style").value()));

	for(const Declaration& d : important) out[d.name] = d.value;

	return out;
}

std::optional<Color> solidColor(Paint::Kind kind, const Color& color, const ComputedStyle& style) {
	if(kind == Paint::Kind::Color) return color;
	if(kind == Paint::Kind::CurrentColor) return style.color;

	return std::nullopt;
}

ComputedStyle computeStyle(const ComputedStyle& parent, const PropertyMap& specified, double percentBase,
	std::vector<std::string>& problems) {
	ComputedStyle s = parent;

	// Reset what does not inherit.
	s.displayed = true;
	s.opacity = 1;
	s.stopColor = {0, 0, 0, 1};
	s.stopOpacity = 1;
	s.unsupportedReferences.clear();

	// color first: currentColor elsewhere refers to it.
	std::vector<std::pair<std::string, std::string>> ordered(specified.begin(), specified.end());

	std::stable_partition(ordered.begin(), ordered.end(), [](const auto& p) { return p.first == "color"; });

	for(const auto& [name, value] : ordered) {
		const std::string word = lower(value);
		const auto bad = [&, &name = name, &value = value] {
			problems.push_back("unsupported value '" + value + "' for " + name);
		};

		if(WITHOUT_EFFECT.count(name)) continue;

		if(!SUPPORTED.count(name)) {
			problems.push_back("unsupported property '" + name + "'");
			continue;
		}

		// inherit: the parent's value (the non-inherited ones included).
		if(word == "inherit") {
			if(name == "opacity") s.opacity = parent.opacity;
			else if(name == "display") s.displayed = parent.displayed;
			else if(name == "stop-color") s.stopColor = parent.stopColor;
			else if(name == "stop-opacity") s.stopOpacity = parent.stopOpacity;

			continue;
		}

		if(name == "fill" || name == "stroke") {
			const std::optional<Paint> p = parsePaint(value);

			if(!p) bad();
			else (name == "fill" ? s.fill : s.stroke) = *p;
		} else if(name == "color") {
			if(word == "currentcolor") continue;

			const std::optional<Color> c = parseColor(value);

			if(!c) bad();
			else s.color = *c;
		} else if(name == "stop-color") {
			const std::optional<Color> c = word == "currentcolor" ? std::optional<Color>(s.color) : parseColor(value);

			if(!c) bad();
			else s.stopColor = *c;
		} else if(name == "fill-opacity" || name == "stroke-opacity" || name == "opacity" || name == "stop-opacity") {
			const std::optional<double> v = parseFraction(value);

			if(!v) {
				bad();
				continue;
			}

			double& target = name == "fill-opacity" ? s.fillOpacity
				: name == "stroke-opacity"         ? s.strokeOpacity
				: name == "opacity"                ? s.opacity
												   : s.stopOpacity;

			target = clamp01(*v);
		} else if(name == "fill-rule") {
			if(word == "nonzero") s.fillRule = FillRule::NonZero;
			else if(word == "evenodd") s.fillRule = FillRule::EvenOdd;
			else bad();
		} else if(name == "stroke-width") {
			const std::optional<double> v = parseLength(value, percentBase);

			if(!v || *v < 0) bad();
			else s.strokeWidth = *v;
		} else if(name == "stroke-linecap") {
			if(word == "butt") s.lineCap = canvas::LineCap::Butt;
			else if(word == "round") s.lineCap = canvas::LineCap::Round;
			else if(word == "square") s.lineCap = canvas::LineCap::Square;
			else bad();
		} else if(name == "stroke-linejoin") {
			// miter-clip and arcs (SVG 2) are drawn as miter, which they equal below the limit.
			if(word == "miter" || word == "miter-clip") s.lineJoin = canvas::LineJoin::Miter;
			else if(word == "round") s.lineJoin = canvas::LineJoin::Round;
			else if(word == "bevel") s.lineJoin = canvas::LineJoin::Bevel;
			else bad();
		} else if(name == "stroke-miterlimit") {
			const std::optional<double> v = parseNumber(value);

			if(!v || *v < 1) bad();
			else s.miterLimit = *v;
		} else if(name == "stroke-dasharray") {
			const std::optional<std::vector<double>> v = parseDashArray(value, percentBase);

			if(!v) bad();
			else s.dashArray = *v;
		} else if(name == "stroke-dashoffset") {
			const std::optional<double> v = parseLength(value, percentBase);

			if(!v) bad();
			else s.dashOffset = *v;
		} else if(name == "visibility") {
			if(word == "visible") s.visible = true;
			else if(word == "hidden" || word == "collapse") s.visible = false;
			else bad();
		} else if(name == "display") {
			s.displayed = word != "none";
		} else if(word != "none") {
			// clip-path, mask, filter, markers.
			s.unsupportedReferences.push_back(name + " '" + value + "'");
		}
	}

	return s;
}

} // namespace slughorn::svg
