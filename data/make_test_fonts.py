#!/usr/bin/python3
"""Generates the small test fonts in data/ (see data/README.md for what each contains).

    /usr/bin/python3 data/make_test_fonts.py            # (re)writes the fonts next to this script
    /usr/bin/python3 data/make_test_fonts.py --check    # exit 1 unless the committed fonts are these bytes
    /usr/bin/python3 data/make_test_fonts.py --out DIR  # writes them to DIR

Needs Debian's python3-fonttools (hence /usr/bin/python3). The output is deterministic: fixed
head timestamps and no other time- or environment-dependent data, so every run writes the same
bytes (the --check mode, run by CTest, holds the committed files to that).

The numbers here (coordinates, palettes, stops) are what tests/slughorn/test_freetype_color.cpp
checks the loader against; change both together.
"""

import argparse
import io
import os
import sys

from fontTools.colorLib.builder import buildCOLR, buildCPAL
from fontTools.fontBuilder import FontBuilder
from fontTools.pens.t2CharStringPen import T2CharStringPen
from fontTools.pens.ttGlyphPen import TTGlyphPen
from fontTools.ttLib.tables import otTables as ot

UNITS_PER_EM = 1000
ASCENT = 800
DESCENT = 200
ADVANCE = 1000
# 2024-01-01 00:00:00 UTC in seconds since 1904-01-01 (the head table's epoch).
TIMESTAMP = 3786825600

CFF_FONT = "SlughornTestCFF.otf"
COLRV0_FONT = "SlughornTestCOLRv0.ttf"
COLRV1_FONT = "SlughornTestCOLRv1.ttf"

# A cubic quarter circle's handle length, as a fraction of the radius.
KAPPA = 0.5522847498


def finish(fb, family):
    fb.setupHorizontalHeader(ascent=ASCENT, descent=-DESCENT)
    fb.setupNameTable({"familyName": family, "styleName": "Regular"})
    fb.setupOS2(sTypoAscender=ASCENT, sTypoDescender=-DESCENT, usWinAscent=ASCENT, usWinDescent=DESCENT,
                sCapHeight=700, sxHeight=500)
    fb.setupPost()
    fb.font["head"].created = TIMESTAMP
    fb.font["head"].modified = TIMESTAMP
    fb.font.recalcTimestamp = False
    out = io.BytesIO()
    fb.save(out)
    return out.getvalue()


# --- CFF (cubic) outlines ------------------------------------------------------------------------

def cubic_circle(pen, cx, cy, r):
    """A counter-clockwise circle of four cubics."""
    k = KAPPA * r
    pen.moveTo((cx + r, cy))
    pen.curveTo((cx + r, cy + k), (cx + k, cy + r), (cx, cy + r))
    pen.curveTo((cx - k, cy + r), (cx - r, cy + k), (cx - r, cy))
    pen.curveTo((cx - r, cy - k), (cx - k, cy - r), (cx, cy - r))
    pen.curveTo((cx + k, cy - r), (cx + r, cy - k), (cx + r, cy))
    pen.closePath()


def cubic_circle_clockwise(pen, cx, cy, r):
    k = KAPPA * r
    pen.moveTo((cx + r, cy))
    pen.curveTo((cx + r, cy - k), (cx + k, cy - r), (cx, cy - r))
    pen.curveTo((cx - k, cy - r), (cx - r, cy - k), (cx - r, cy))
    pen.curveTo((cx - r, cy + k), (cx - k, cy + r), (cx, cy + r))
    pen.curveTo((cx + k, cy + r), (cx + r, cy + k), (cx + r, cy))
    pen.closePath()


def make_cff():
    glyphs = {}

    pen = T2CharStringPen(ADVANCE, None)
    glyphs[".notdef"] = pen.getCharString()

    # 'O': a ring, outer counter-clockwise and inner clockwise (nonzero leaves a hole).
    pen = T2CharStringPen(ADVANCE, None)
    cubic_circle(pen, 500, 350, 350)
    cubic_circle_clockwise(pen, 500, 350, 200)
    glyphs["O"] = pen.getCharString()

    # 'S': one contour of strongly bent cubics, including an inflected one.
    pen = T2CharStringPen(ADVANCE, None)
    pen.moveTo((150, 100))
    pen.curveTo((400, -50), (900, 100), (700, 350))
    pen.curveTo((550, 500), (100, 450), (300, 650))
    pen.curveTo((450, 800), (800, 700), (850, 600))
    pen.lineTo((750, 550))
    pen.curveTo((700, 650), (450, 700), (400, 600))
    pen.curveTo((300, 450), (1000, 500), (800, 250))
    pen.curveTo((650, 50), (300, 50), (250, 200))
    pen.closePath()
    glyphs["S"] = pen.getCharString()

    # 'L': straight lines only (they must stay exact).
    pen = T2CharStringPen(ADVANCE, None)
    pen.moveTo((150, 0))
    pen.lineTo((700, 0))
    pen.lineTo((700, 120))
    pen.lineTo((290, 120))
    pen.lineTo((290, 700))
    pen.lineTo((150, 700))
    pen.closePath()
    glyphs["L"] = pen.getCharString()

    order = [".notdef", "L", "O", "S"]
    fb = FontBuilder(UNITS_PER_EM, isTTF=False)
    fb.setupGlyphOrder(order)
    fb.setupCharacterMap({ord("L"): "L", ord("O"): "O", ord("S"): "S"})
    fb.setupCFF("SlughornTestCFF-Regular", {"FullName": "Slughorn Test CFF"}, glyphs, {})
    fb.setupHorizontalMetrics({name: (ADVANCE, 0) for name in order})
    return finish(fb, "Slughorn Test CFF")


# --- TrueType layer glyphs shared by the color fonts ---------------------------------------------

def tt_rect(x0, y0, x1, y1):
    pen = TTGlyphPen(None)
    pen.moveTo((x0, y0))
    pen.lineTo((x1, y0))
    pen.lineTo((x1, y1))
    pen.lineTo((x0, y1))
    pen.closePath()
    return pen.glyph()


def tt_diamond(cx, cy, r):
    """A circle-like shape of four quadratics through (cx +- r, cy), (cx, cy +- r)."""
    pen = TTGlyphPen(None)
    pen.moveTo((cx + r, cy))
    pen.qCurveTo((cx + r, cy + r), (cx, cy + r))
    pen.qCurveTo((cx - r, cy + r), (cx - r, cy))
    pen.qCurveTo((cx - r, cy - r), (cx, cy - r))
    pen.qCurveTo((cx + r, cy - r), (cx + r, cy))
    pen.closePath()
    return pen.glyph()


LAYER_GLYPHS = {
    "square": lambda: tt_rect(100, 100, 700, 700),
    "disc": lambda: tt_diamond(500, 400, 300),
    "bar": lambda: tt_rect(300, 100, 500, 700),
}


def color_font(family, color_glyphs, palettes, colr):
    """A TrueType font whose base glyphs (mapped at color_glyphs' codepoints) are a square
    fallback outline, with the layer glyphs unmapped."""
    names = [name for name, _ in color_glyphs]
    order = [".notdef"] + list(LAYER_GLYPHS) + names
    glyf = {".notdef": TTGlyphPen(None).glyph()}
    glyf.update({name: make() for name, make in LAYER_GLYPHS.items()})
    glyf.update({name: tt_rect(100, 100, 700, 700) for name in names})

    fb = FontBuilder(UNITS_PER_EM, isTTF=True)
    fb.setupGlyphOrder(order)
    fb.setupCharacterMap({codepoint: name for name, codepoint in color_glyphs})
    fb.setupGlyf(glyf)
    fb.setupHorizontalMetrics({name: (ADVANCE, glyf[name].xMin if hasattr(glyf[name], "xMin") else 0)
                               for name in order})
    fb.font["CPAL"] = buildCPAL(palettes)
    fb.font["COLR"] = colr(fb.font.getReverseGlyphMap())
    return finish(fb, family)


# CPAL colors are (r, g, b, a) in [0, 1]; they become 8-bit BGRA in the font.
PALETTES = [
    [(1.0, 0.0, 0.0, 1.0), (0.0, 0.0, 1.0, 1.0), (0.0, 1.0, 0.0, 1.0), (1.0, 1.0, 0.0, 1.0)],
    [(0.0, 1.0, 1.0, 1.0), (1.0, 0.0, 1.0, 1.0), (0.0, 0.0, 0.0, 1.0), (1.0, 1.0, 1.0, 1.0)],
]

# COLRv0: base glyph -> [(layer glyph, palette index)]; 0xFFFF is the foreground color.
COLRV0_GLYPHS = [("twoLayers", 0xE000), ("threeLayers", 0xE001)]
COLRV0_LAYERS = {
    "twoLayers": [("square", 0), ("disc", 1)],
    "threeLayers": [("square", 2), ("bar", 0xFFFF), ("disc", 3)],
}


def make_colrv0():
    return color_font("Slughorn Test COLRv0", COLRV0_GLYPHS, PALETTES,
                      lambda glyph_map: buildCOLR(COLRV0_LAYERS, version=0, glyphMap=glyph_map))


# --- COLRv1 paint graph ------------------------------------------------------------------------

def solid(index, alpha=1.0):
    return {"Format": ot.PaintFormat.PaintSolid, "PaletteIndex": index, "Alpha": alpha}


def glyph(name, paint):
    return {"Format": ot.PaintFormat.PaintGlyph, "Glyph": name, "Paint": paint}


def color_line(extend, stops):
    return {"Extend": extend,
            "ColorStop": [{"StopOffset": t, "PaletteIndex": i, "Alpha": a} for t, i, a in stops]}


RED_GREEN_BLUE = [(0.0, 0, 1.0), (0.5, 2, 1.0), (1.0, 1, 1.0)]

COLRV1_GLYPHS = [
    ("solidLayers", 0xE100), ("linearPad", 0xE101), ("radialReflect", 0xE102), ("sweepRepeat", 0xE103),
    ("transforms", 0xE104), ("colrGlyphs", 0xE105), ("compositeOver", 0xE106), ("compositeMultiply", 0xE107),
    ("clipped", 0xE108), ("radialFocal", 0xE109),
]


def colrv1_paints():
    return {
        # Two solid layers, the second half transparent.
        "solidLayers": {"Format": ot.PaintFormat.PaintColrLayers, "Layers": [
            glyph("square", solid(0)),
            glyph("disc", solid(1, 0.5)),
        ]},
        # Horizontal red -> green -> blue across the square; p2 above p0 (no rotation).
        "linearPad": glyph("square", {
            "Format": ot.PaintFormat.PaintLinearGradient, "ColorLine": color_line("pad", RED_GREEN_BLUE),
            "x0": 100, "y0": 0, "x1": 700, "y1": 0, "x2": 100, "y2": 300}),
        # Concentric circles around the square's center, reflected beyond r1.
        "radialReflect": glyph("square", {
            "Format": ot.PaintFormat.PaintRadialGradient,
            "ColorLine": color_line("reflect", [(0.0, 0, 1.0), (1.0, 1, 1.0)]),
            "x0": 400, "y0": 400, "r0": 50, "x1": 400, "y1": 400, "r1": 200}),
        # A quarter-turn sweep around the disc's center from 30 degrees, repeated.
        "sweepRepeat": glyph("disc", {
            "Format": ot.PaintFormat.PaintSweepGradient,
            "ColorLine": color_line("repeat", [(0.0, 0, 1.0), (1.0, 2, 1.0)]),
            "centerX": 500, "centerY": 400, "startAngle": 30.0, "endAngle": 120.0}),
        # Every transform paint around the bar; the last one transforms only the gradient.
        "transforms": {"Format": ot.PaintFormat.PaintColrLayers, "Layers": [
            {"Format": ot.PaintFormat.PaintTranslate, "dx": 200, "dy": -50, "Paint": glyph("bar", solid(0))},
            {"Format": ot.PaintFormat.PaintScale, "scaleX": 0.5, "scaleY": 1.25, "Paint": glyph("bar", solid(1))},
            {"Format": ot.PaintFormat.PaintScaleAroundCenter, "scaleX": 1.5, "scaleY": 0.5,
             "centerX": 400, "centerY": 400, "Paint": glyph("bar", solid(2))},
            {"Format": ot.PaintFormat.PaintScaleUniform, "scale": 0.75, "Paint": glyph("bar", solid(3))},
            {"Format": ot.PaintFormat.PaintScaleUniformAroundCenter, "scale": 0.5,
             "centerX": 400, "centerY": 400, "Paint": glyph("bar", solid(0))},
            {"Format": ot.PaintFormat.PaintRotate, "angle": 30.0, "Paint": glyph("bar", solid(1))},
            {"Format": ot.PaintFormat.PaintRotateAroundCenter, "angle": -45.0,
             "centerX": 400, "centerY": 400, "Paint": glyph("bar", solid(2))},
            {"Format": ot.PaintFormat.PaintSkew, "xSkewAngle": 20.0, "ySkewAngle": 0.0,
             "Paint": glyph("bar", solid(3))},
            {"Format": ot.PaintFormat.PaintSkewAroundCenter, "xSkewAngle": 0.0, "ySkewAngle": -15.0,
             "centerX": 400, "centerY": 400, "Paint": glyph("bar", solid(0))},
            {"Format": ot.PaintFormat.PaintTransform,
             "Transform": {"xx": 0.5, "yx": 0.25, "xy": -0.25, "yy": 0.75, "dx": 100, "dy": 50},
             "Paint": glyph("bar", solid(1))},
            glyph("square", {"Format": ot.PaintFormat.PaintRotateAroundCenter, "angle": 90.0,
                             "centerX": 400, "centerY": 400, "Paint": {
                                 "Format": ot.PaintFormat.PaintLinearGradient,
                                 "ColorLine": color_line("pad", RED_GREEN_BLUE),
                                 "x0": 100, "y0": 0, "x1": 700, "y1": 0, "x2": 100, "y2": 300}}),
        ]},
        # Other color glyphs' graphs reused, the second one moved.
        "colrGlyphs": {"Format": ot.PaintFormat.PaintColrLayers, "Layers": [
            {"Format": ot.PaintFormat.PaintColrGlyph, "Glyph": "solidLayers"},
            {"Format": ot.PaintFormat.PaintTranslate, "dx": 100, "dy": 0,
             "Paint": {"Format": ot.PaintFormat.PaintColrGlyph, "Glyph": "linearPad"}},
        ]},
        # Representable: source over backdrop.
        "compositeOver": {"Format": ot.PaintFormat.PaintComposite, "CompositeMode": "src_over",
                          "SourcePaint": glyph("disc", solid(1)), "BackdropPaint": glyph("square", solid(0))},
        # Not representable with layers: the loader must log it.
        "compositeMultiply": {"Format": ot.PaintFormat.PaintComposite, "CompositeMode": "multiply",
                              "SourcePaint": glyph("disc", solid(1)), "BackdropPaint": glyph("square", solid(0))},
        # A clip box that cuts the square (the other glyphs' boxes contain their layers).
        "clipped": glyph("square", solid(2)),
        # Two-point-conical (focal) radial gradient: its circles are the gradient's start and end circles.
        "radialFocal": glyph("square", {
            "Format": ot.PaintFormat.PaintRadialGradient,
            "ColorLine": color_line("pad", [(0.0, 0, 1.0), (1.0, 1, 1.0)]),
            "x0": 300, "y0": 300, "r0": 0, "x1": 400, "y1": 400, "r1": 300}),
    }


COLRV1_CLIP_BOXES = {
    "solidLayers": (100, 100, 800, 700),
    "linearPad": (100, 100, 700, 700),
    "clipped": (200, 200, 600, 600),
}


def make_colrv1():
    return color_font("Slughorn Test COLRv1", COLRV1_GLYPHS, PALETTES,
                      lambda glyph_map: buildCOLR(colrv1_paints(), version=1, glyphMap=glyph_map,
                                                  clipBoxes=COLRV1_CLIP_BOXES))


FONTS = {CFF_FONT: make_cff, COLRV0_FONT: make_colrv0, COLRV1_FONT: make_colrv1}


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--out", default=os.path.dirname(os.path.abspath(__file__)), help="output folder")
    parser.add_argument("--check", action="store_true", help="compare with the files in --out instead of writing")
    args = parser.parse_args()

    stale = []
    for name, make in FONTS.items():
        data = make()
        path = os.path.join(args.out, name)
        if args.check:
            try:
                with open(path, "rb") as f:
                    same = f.read() == data
            except OSError:
                same = False
            if not same:
                stale.append(path)
        else:
            with open(path, "wb") as f:
                f.write(data)
            print(f"{path}: {len(data)} bytes")

    for path in stale:
        print(f"{path}: differs from what make_test_fonts.py generates", file=sys.stderr)
    return 1 if stale else 0


if __name__ == "__main__":
    sys.exit(main())
