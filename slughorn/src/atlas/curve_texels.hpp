#pragma once

// One shape's curve texels (FORMAT.md, "Curve texture"): its local curves in runs of
// endpoint-sharing quadratics, a (p1, p2) texel per curve and a closing (p3) texel per run.
// Atlas::build() packs with it and the file readers rebuild the curve texture with it, so a
// read atlas holds exactly the texture build() made.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "slughorn/curve.hpp"

namespace slughorn {

// Bytes of one RGBA32F curve texel.
inline constexpr std::size_t CURVE_TEXEL_BYTES = 4 * sizeof(slug_t);

// Runs of `localCurves`: a run continues while a curve's p1 equals (float ==) the previous p3.
// The shape takes localCurves.size() + runs texels.
uint32_t curveRunCount(const Curves& localCurves);

// Appends the texels of `localCurves` (whose run count is `runs`) to `bytes`; when given,
// `curveTexel` receives each curve's texel counted from the shape's first.
void appendCurveTexels(const Curves& localCurves, uint32_t runs, std::vector<uint8_t>& bytes, std::vector<uint32_t>* curveTexel);

} // namespace slughorn
