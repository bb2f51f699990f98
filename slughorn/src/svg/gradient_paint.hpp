#pragma once

// <linearGradient> and <radialGradient> as fill and stroke paints: attributes and stops
// inherited through href chains, gradientUnits (userSpaceOnUse or objectBoundingBox) and
// gradientTransform applied, registered through the Canvas as atlas gradients (pad spread).

#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include <pugixml.hpp>

#include "slughorn/canvas.hpp"
#include "slughorn/gradient.hpp"
#include "svg/affine.hpp"
#include "svg/style_sheet.hpp"

namespace slughorn::svg {

// A document's elements by id (the first of a repeated id).
using ElementIds = std::unordered_map<std::string, pugi::xml_node>;

// A gradient element with its href chain resolved.
struct GradientDefinition {
	bool radial = false;
	bool userSpace = false; // gradientUnits="userSpaceOnUse"
	Affine transform;       // gradientTransform
	// The geometry attributes (x1 .. y2, or cx, cy, r, fx, fy, fr) as written, inherited ones included.
	std::unordered_map<std::string, std::string> geometry;
	std::vector<GradientStop> stops;
	GradientInfo::Spread spread = GradientInfo::Spread::Pad; // spreadMethod
};

// The definition of the gradient element `node`; problems (malformed attributes, href cycles,
// an unknown spreadMethod) are appended to `problems`.
GradientDefinition resolveGradient(const pugi::xml_node& node, const ElementIds& ids, const StyleSheet& sheet,
	std::vector<std::string>& problems);

// What a gradient paints on one element.
struct GradientPaint {
	enum class Kind { None, Solid, Gradient };

	Kind kind = Kind::None;
	Color color;                   // Solid
	canvas::GradientHandle handle; // Gradient
};

// The user-space box of the painted element.
struct BoundingBox {
	double x = 0, y = 0, width = 0, height = 0;
};

// The paint of `gradient` on an element whose user space maps to em-space by `ctm`, with
// bounding box `box` and a viewport of `viewportWidth` x `viewportHeight` (percentages of
// userSpaceOnUse). Registers the gradient through `canvas`. No stops paint nothing, one stop or a
// degenerate geometry paints the last stop's color (SVG's rules); so does an objectBoundingBox
// gradient on an element whose box has no area.
GradientPaint gradientPaint(canvas::Canvas& canvas, const GradientDefinition& gradient, const BoundingBox& box,
	const Affine& ctm, double viewportWidth, double viewportHeight, std::vector<std::string>& problems);

} // namespace slughorn::svg
