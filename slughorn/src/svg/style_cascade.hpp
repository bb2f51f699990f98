#pragma once

// The CSS cascade and inheritance for SVG's painting properties: presentation attributes, then
// <style> rules by specificity and order, then the style attribute, then !important
// declarations; inherited properties come from the parent's computed style.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include <pugixml.hpp>

#include "slughorn/color.hpp"
#include "slughorn/path.hpp"
#include "slughorn/shape.hpp"
#include "svg/style_sheet.hpp"

namespace slughorn::svg {

using PropertyMap = std::map<std::string, std::string>;

// The specified values of `node`'s properties (names lower-case), cascaded.
PropertyMap specifiedProperties(const pugi::xml_node& node, const StyleSheet& sheet);

// True when `name` is a property (so as an attribute it is a presentation attribute).
bool isProperty(const std::string& name);

// fill and stroke.
struct Paint {
	enum class Kind { None, Color, CurrentColor, Url };

	Kind kind = Kind::None;
	Color color;
	std::string url;          // the id a url(#id) names
	Kind fallback = Kind::None; // what a url that resolves to nothing paints: None, Color or CurrentColor
	Color fallbackColor;
	bool hasFallback = false;   // the fallback was written (no warning when it is taken)
};

struct ComputedStyle {
	// Inherited.
	Paint fill{Paint::Kind::Color, Color{0, 0, 0, 1}, {}, Paint::Kind::None, {}, false};
	double fillOpacity = 1;
	FillRule fillRule = FillRule::NonZero;
	Paint stroke;
	double strokeOpacity = 1;
	double strokeWidth = 1;
	canvas::LineCap lineCap = canvas::LineCap::Butt;
	canvas::LineJoin lineJoin = canvas::LineJoin::Miter;
	double miterLimit = 4;
	std::vector<double> dashArray;
	double dashOffset = 0;
	Color color{0, 0, 0, 1};
	bool visible = true;
	// Not inherited.
	bool displayed = true;
	double opacity = 1;
	Color stopColor{0, 0, 0, 1};
	double stopOpacity = 1;
	// Non-"none" clip-path, mask, filter and marker values (reported, not applied).
	std::vector<std::string> unsupportedReferences;
};

// The computed style of an element whose parent computed `parent`; `percentBase` is the
// viewport's normalized diagonal (stroke-width and dash percentages). Values that do not parse,
// and properties that are not supported, are appended to `problems` and ignored.
ComputedStyle computeStyle(const ComputedStyle& parent, const PropertyMap& specified, double percentBase,
	std::vector<std::string>& problems);

// The color a paint resolves to under `style` (its currentColor), or nothing for none or url.
std::optional<Color> solidColor(Paint::Kind kind, const Color& color, const ComputedStyle& style);

} // namespace slughorn::svg
