#pragma once

// Names of enumerations and counters in atlas files, shared by the writer and the reader.

#include <array>
#include <cstdint>
#include <utility>

#include "slughorn/atlas.hpp"

namespace slughorn::serial::detail {

// The format string of each texture, as in glTF-like bufferViews.
inline constexpr const char* BAND_TEXTURE_FORMAT = "RGBA16UI";
inline constexpr const char* GRADIENT_TEXTURE_FORMAT = "RGBA8";
// Em-space curves of all shapes (serial/curve_runs.hpp).
inline constexpr const char* CURVE_RUNS_FORMAT = "CURVE_RUNS";
// The binary shape table of .slugb files (serial/shape_table.hpp).
inline constexpr const char* SHAPE_TABLE_FORMAT = "SHAPES";

// The optional digest of a .slugb file's views (serial/content_digest.hpp).
inline constexpr const char* CONTENT_DIGEST_FIELD = "content_digest";

// asset.version of this library's layout; "1.0" is slughorn 1.x.
inline constexpr const char* ASSET_VERSION = "2.0";
inline constexpr const char* UPSTREAM_ASSET_VERSION = "1.0";

inline constexpr std::array<std::pair<const char*, FillRule>, 2> FILL_RULES{{
	{"nonzero", FillRule::NonZero}, {"evenodd", FillRule::EvenOdd}}};

inline constexpr std::array<std::pair<const char*, GradientInfo::Type>, 4> GRADIENT_TYPES{{
	{"linear", GradientInfo::Type::Linear}, {"radial", GradientInfo::Type::Radial},
	{"affine_radial", GradientInfo::Type::AffineRadial}, {"sweep", GradientInfo::Type::Sweep}}};

inline constexpr std::array<std::pair<const char*, GradientInfo::Spread>, 3> GRADIENT_SPREADS{{
	{"pad", GradientInfo::Spread::Pad}, {"reflect", GradientInfo::Spread::Reflect}, {"repeat", GradientInfo::Spread::Repeat}}};

// packing_stats members, in file order.
using StatsField = uint32_t Atlas::PackingStats::*;
inline constexpr std::array<std::pair<const char*, StatsField>, 17> PACKING_STATS{{
	{"shapes", &Atlas::PackingStats::shapes},
	{"empty_shapes", &Atlas::PackingStats::emptyShapes},
	{"composites", &Atlas::PackingStats::composites},
	{"gradients", &Atlas::PackingStats::gradients},
	{"curves", &Atlas::PackingStats::curves},
	{"contour_runs", &Atlas::PackingStats::contourRuns},
	{"curve_texels", &Atlas::PackingStats::curveTexels},
	{"bands", &Atlas::PackingStats::bands},
	{"indirection_tables", &Atlas::PackingStats::indirectionTables},
	{"band_header_texels", &Atlas::PackingStats::bandHeaderTexels},
	{"band_list_entries", &Atlas::PackingStats::bandListEntries},
	{"shared_band_lists", &Atlas::PackingStats::sharedBandLists},
	{"axis_parallel_dropped", &Atlas::PackingStats::axisParallelDropped},
	{"band_texels", &Atlas::PackingStats::bandTexels},
	{"texture_width", &Atlas::PackingStats::textureWidth},
	{"curve_texture_height", &Atlas::PackingStats::curveTextureHeight},
	{"band_texture_height", &Atlas::PackingStats::bandTextureHeight}}};

} // namespace slughorn::serial::detail
