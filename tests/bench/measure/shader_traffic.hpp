#pragma once

// A CPU model of the fragment shader's texture traffic: it replays the band traversal of
// shaders/slug_coverage.glsl (slug_coverage), slug_fragment.glsl (plain and text mode) and
// slug_exact_area.glsl (the exact-area mode) on a built atlas' bytes and counts what each fragment fetches, without the coverage arithmetic.
// These counters do not depend on the GPU; llvmpipe's frame times do (its ALU / memory balance is
// not a real GPU's), so benches print both.
//
// Counted: every texelFetch the shader issues per fragment, by kind, the curves it evaluates
// (the shader's iters) and the longest chain of dependent fetches. A fetch depends on an earlier
// one when its address is computed from that fetch's value, or when whether it runs at all is
// decided by a branch on that value (the constant-cell exit, a list walk's behind-the-ray exit).
// The chain is the number of fetch latencies one fragment waits in sequence when the GPU issues
// every other fetch as early as that allows. Not counted: the shape and layer records (read per
// vertex), footprint pieces and debug modes (off by default).

#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

#include <slughorn/atlas.hpp>
#include <slughorn/composite_shape.hpp>
#include <slughorn/ray_walk.hpp>

namespace slughorn::bench {

// What a fetch reads.
enum class Fetch : uint8_t {
	IndirectionSlot, // a band index from an axis' 32-slot table
	CellState,       // a texel of the constant-cell table
	BandHeader,      // a band's (count, list offset)
	CurveList,       // a texel of four curve references
	CurveTexel,      // (p1, p2) or p3 of a curve: two per curve
	GradientRamp,    // the gradient texture (a layer with a gradient)
	Count
};

inline constexpr std::size_t FETCH_KINDS = std::size_t(Fetch::Count);

// Short label of a fetch kind, for tables.
std::string_view fetchName(Fetch kind);

// Which coverage code a fragment runs (osgSlug::setTextMode, osgSlug::setQualityMode).
enum class FragmentMode : uint8_t {
	Plain, // slug_coverage
	Text,  // slug_textGridCoverage
	Exact  // slug_exactCoverage
};

// The traffic of one coverage evaluation or one fragment.
struct Traffic {
	std::array<uint32_t, FETCH_KINDS> fetches{};
	uint32_t curves = 0; // curves evaluated
	uint32_t chain = 0;  // longest chain of dependent fetches

	uint32_t totalFetches() const;

};

// Sums over the fragments of a scene.
struct SceneTraffic {
	uint64_t fragments = 0;
	std::array<uint64_t, FETCH_KINDS> fetches{};
	uint64_t curves = 0;
	uint64_t chainSum = 0;
	uint32_t longestChain = 0;

	void add(const Traffic& fragment);

	uint64_t totalFetches() const;
	double fetchesPerFragment() const;
	double fetchesPerFragment(Fetch kind) const;
	double curvesPerFragment() const;
	double meanChain() const;
};

class ShaderTrafficModel {
public:
	// How far the vertex stage dilates an unrotated, unskewed quad, plain or in text mode
	// (slug_vertex.glsl's SLUG_FRINGE without footprint pieces, plus SLUG_FRINGE_MARGIN).
	static constexpr double FRINGE_MARGIN_PIXELS = 0.0625;
	static constexpr double DILATION_PIXELS = 0.5 + FRINGE_MARGIN_PIXELS;

	// `atlas` must be built and outlive the model.
	explicit ShaderTrafficModel(const Atlas& atlas);

	// One slug_coverage call at a shape-local point, ppuX / ppuY pixels per local unit along
	// each ray.
	Traffic coverage(const Shape& shape, slug_t localX, slug_t localY, slug_t ppuX, slug_t ppuY) const;

	// One fragment of an unrotated, unskewed layer (ppu pixels per local unit on both axes):
	// one coverage call, text mode's grid (slug_textGridCoverage: one constant-cell test, two
	// horizontal and two vertical band walks), or the exact area (slug_exactCoverage: one
	// constant-cell test, a horizontal walk per band the pixel's rows overlap).
	Traffic fragment(const Shape& shape, slug_t localX, slug_t localY, slug_t ppu, FragmentMode mode) const;

	// Every fragment the quads of `composite` shade when it is drawn 2D, one object unit per
	// pixel, y up, its origin at pixel position (originX, originY), into a width x height
	// viewport (a fragment is a pixel whose center lies in a dilated quad; quads that overlap
	// each shade their own). Layers without a shape in the atlas, empty or hidden ones shade
	// none; effects (rotations) are not applied.
	void addComposite(SceneTraffic& scene, const CompositeShape& composite, double originX, double originY, uint32_t width, uint32_t height,
		FragmentMode mode) const;

private:
	// The coverage code of `mode` at a shape-local point.
	Traffic traverse(const Shape& shape, slug_t localX, slug_t localY, slug_t ppuX, slug_t ppuY, FragmentMode mode) const;
	uint32_t bandChannel(std::size_t texel, uint32_t channel) const;
	float curveChannel(std::size_t texel, uint32_t channel) const;

	const Atlas& _atlas;
	std::vector<RayWalk> _walks;  // each shape's, by index (what its shader record holds)
};

} // namespace slughorn::bench
