#pragma once

// SVG import (option SLUGHORN_SVG): an SVG document becomes Canvas shapes, gradients and one
// CompositeShape per file in an Atlas. The XML is parsed by pugixml; everything SVG is ours.
// README.md ("SVG import") lists what is supported and what is reported as unsupported.

#include <string>
#include <string_view>
#include <vector>

#include "atlas.hpp"
#include "key.hpp"

namespace slughorn::svg {

// What one import added to the atlas.
struct ImportResult {
	// The file's composite: its stem, or stem_2, stem_3, ... when the atlas already has the stem.
	Key key;
	// "<key>#<id>" composites, one per element with an id that drew layers (all of them, fill
	// and stroke, its descendants' included), in document order.
	std::vector<Key> elementKeys;
	// The viewport in user units (px); the composite spans x in [0, 1], y in [0, height / width]
	// em: 1 em = the viewport's width, origin at its lower-left corner, y up.
	double width = 0;
	double height = 0;
	// Malformed path data and unsupported elements, attributes and values, each as
	// "<file>:<line>: <element>[ id='..']: what", in document order. The rest still loads.
	std::vector<std::string> warnings;
};

// Imports the SVG document `text`; `name` names it in messages and `stem` keys its composite.
// Throws std::runtime_error "<name>:<line>: malformed XML: ..." for XML that does not parse and
// std::runtime_error naming the file when the root is not <svg> or the viewport is empty.
ImportResult importSvg(Atlas& atlas, std::string_view text, const std::string& name, const std::string& stem);

// importSvg() of the file at `path`, keyed by its stem (file name without directory and
// extension). Throws std::runtime_error naming the file when it cannot be read.
ImportResult importSvgFile(Atlas& atlas, const std::string& path);

} // namespace slughorn::svg
