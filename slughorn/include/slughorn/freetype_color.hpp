#pragma once

// The FreeType backend's color glyphs: COLRv1 paint graphs and COLRv0 layers into multi-layer
// CompositeShapes. Part of slughorn/freetype.hpp (which includes this file); its implementation
// (slughorn/impl/freetype_color.hpp) is compiled with freetype.hpp's, under the same
// SLUGHORN_FREETYPE_IMPLEMENTATION.
//
// Each color glyph becomes one CompositeShape, registered in the atlas under Key(codepoint), whose
// layers draw shapes keyed "<codepoint key>/<layer>" (e.g. "U+E100/0"), with their curves already
// placed by the paint's transforms in the glyph's em-space (layer transform 0, scale 1). COLRv1 is
// tried first, then COLRv0. The COLRv1 paint graph is read from the raw COLR table by
// slughorn/detail/colr_table.hpp (FreeType's own COLRv1 API is disabled in Debian's 2.12.1); FreeType
// supplies the outlines, the palettes and the COLRv0 layers. Layer colors come from `palette`
// (FT_Palette_Select); a null palette resolves every palette color to opaque white, palette
// index 0xFFFF is the foreground color (opaque black, FreeType's default) and an index beyond
// the palette is logged and white.
//
// The paint graph is flattened into layers drawn in order:
//  - PaintSolid fills a layer with a flat color (alpha included).
//  - Linear, radial and sweep gradients become GradientInfo registered with Atlas::addGradient (the
//    layer's color is opaque white, gradientId set). The color line is resampled into stops over
//    the parameter range that the layer's outline (cut to the clip box, when there is one) covers,
//    so pad, repeat and reflect extend modes are all exact up to the 256-texel ramp; at most
//    MAX_EXTEND_PERIODS repetitions, beyond which the gradient is padded and that is logged.
//    Linear: p2 rotates the gradient as the spec says. Radial: the two circles must be concentric
//    (else logged, drawn around c1); AffineRadial under non-similar transforms. Sweep: angles
//    counter-clockwise from +x in the y-up font space.
//  - PaintTransform/Translate/Scale/Rotate/Skew (all their around-center and uniform variants)
//    compose; skew as x' = x - tan(xSkew) y, y' = y + tan(ySkew) x (Skia's convention).
//  - PaintGlyph gives the layer its outline; PaintColrGlyph and PaintColrLayers recurse.
//  - PaintComposite: SRC_OVER, DEST_OVER, SRC, DEST and CLEAR are exact with layers; every other
//    mode cannot be represented and is logged at LOG_WARN, then drawn as source over backdrop.
//  - A clip box that cuts a layer's outline is logged at LOG_WARN (layers are not cut). Glyphs
//    nested inside a PaintGlyph's fill are drawn with their own outlines only (logged); so is a
//    fill outside any PaintGlyph (skipped). Variable paints are read at the default instance.
//  - Malformed COLR data is logged at LOG_WARN with the reader's message and the glyph skipped.
//
// LoadConfig: `strategy` places the bands of every layer shape; `uniform` does not apply to
// color glyphs. loadColorGlyphs() reads the COLR table once for all its codepoints.
//
// Loaders return whether (or how many) color glyphs they added. A codepoint whose composite is
// already in the atlas is skipped (LOG_INFO) and the existing composite is handed back; a
// codepoint the font lacks, or one without a color glyph, is skipped at LOG_NOTICE.

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_ADVANCES_H
#include FT_COLOR_H

#include "atlas.hpp"
#include "composite_shape.hpp"
#include "freetype.hpp"

namespace slughorn::freetype {

// Most repetitions of a repeat/reflect color line resampled into one gradient ramp.
inline constexpr std::size_t MAX_EXTEND_PERIODS = 64;

// Most nested paints followed, and most paint tables read for one color glyph: guards against
// absurd paint graphs (a PaintColrGlyph cycle is detected and skipped on its own).
inline constexpr int MAX_PAINT_DEPTH = 64;
inline constexpr std::size_t MAX_PAINTS_PER_GLYPH = 65536;

// Most layers of one color glyph (each one an atlas shape): a glyph with more (a COLRv0 record's
// numLayers, checked before any layer is read; a COLRv1 graph's PaintGlyph layers, as they are
// reached) is skipped with a LOG_WARN line naming the font, the glyph and the field. Emoji fonts
// use tens of layers per glyph, a few hundred at most.
inline constexpr std::size_t MAX_COLOR_GLYPH_LAYERS = 4096;

// Loads the color glyph for `codepoint` into the atlas and `composite`; true when it was added.
// Throws std::invalid_argument for a null face.
bool loadColorGlyph(FT_Face face, uint32_t codepoint, const FT_Color* palette, Atlas& atlas,
	CompositeShape& composite, const LoadConfig& config = {});

// loadColorGlyph() for each codepoint; every loaded or already present composite lands in
// `composites`, keyed by codepoint. Returns how many were added.
std::size_t loadColorGlyphs(FT_Face face, const std::vector<uint32_t>& codepoints, const FT_Color* palette,
	Atlas& atlas, std::map<uint32_t, CompositeShape>& composites, const LoadConfig& config = {});

// The color glyphs of glyphs by index, each composite under its IndexedGlyph key and its layer
// shapes under "<key>/<layer>" (how a font in its own key range of a shared atlas, or shaped text,
// reaches them). A glyph without color layers is skipped without a log line and, when
// `uncolored` is given, appended to it (to load its outline instead); one whose composite is
// already in the atlas is skipped. Returns how many were added.
std::size_t loadColorGlyphIndices(FT_Face face, const std::vector<IndexedGlyph>& glyphs, const FT_Color* palette, Atlas& atlas,
	std::vector<IndexedGlyph>* uncolored, const LoadConfig& config = {});

// loadColorGlyphs() of a font file with its first palette (none: opaque white). Throws
// std::runtime_error naming the path and FreeType's error when the file is missing or corrupt.
std::size_t loadEmojiFont(const std::string& path, const std::vector<uint32_t>& codepoints, Atlas& atlas,
	std::map<uint32_t, CompositeShape>& composites, const LoadConfig& config = {});

} // namespace slughorn::freetype

#ifdef SLUGHORN_FREETYPE_IMPLEMENTATION
#include "impl/freetype.hpp"
#include "impl/freetype_color.hpp"
#endif
