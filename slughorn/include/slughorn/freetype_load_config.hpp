#pragma once

// The options of the FreeType loaders (slughorn/freetype.hpp), without FreeType's headers: code
// that only passes a LoadConfig along (osgSlug::Font) needs no FreeType include path.

#include "atlas.hpp"
#include "log.hpp"

namespace slughorn::freetype {

using slughorn::LOG_INFO;
using slughorn::LOG_NOTICE;
using slughorn::LOG_WARN;
using LogCallback = slughorn::LogCallback;

// Options for every loader; the default is right for plain text.
struct LoadConfig {
	// Band placement applied to each glyph's curves (sets ShapeInfo::splitsX/splitsY).
	Atlas::SplitStrategy strategy = {};
	// Receives the skip and failure lines; empty discards them.
	LogCallback log = {};
	// One shared em box for every glyph of the call (glyph-swap cycling, e.g. a digit counter):
	// the union of their boxes. Equal advances (tabular digits) keep the curves in place;
	// otherwise each glyph is centered horizontally in the union box (logged at LOG_INFO).
	bool uniform = false;
};

} // namespace slughorn::freetype
