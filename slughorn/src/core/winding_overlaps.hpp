#pragma once

// Shape::windingOverlaps for the build (and !exact::hasSimpleWinding for exact coverage): the
// test FORMAT.md defines, with the work whose answer is known skipped and the buffers kept from
// one shape to the next.

#include <cstddef>
#include <vector>

#include "core/quadratic_geometry.hpp"
#include "slughorn/curve.hpp"

namespace slughorn {

class WindingOverlapTest {
public:
	// Whether some region of the local curves has a winding number other than 0 and one common
	// +-1, or two curves meet (closer than 1e-9 of the extent) other than neighbours at their
	// joint. False for no curves, true when a coordinate is not finite. `extent` is
	// exactExtent(localCurves) (the band builder has it).
	bool overlaps(const Curves& localCurves, const CurveExtent& extent);

private:
	bool anyCurvesMeet(double tolerance);
	bool regionWindingsUniform(const Curves& curves);

	// Sweep entry: a curve's box extent along the sweep axis and the other one.
	struct Entry {
		double lo;
		double hi;
		double otherLo;
		double otherHi;
		std::size_t curve;
	};

	std::vector<geometry::Quadratic> _curves;
	std::vector<geometry::Box> _boxes;
	std::vector<std::size_t> _contourStart;
	std::vector<std::size_t> _next;
	std::vector<Entry> _entries;
	Curves _crossing;
};

} // namespace slughorn
