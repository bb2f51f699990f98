#pragma once

// Shape::windingOverlaps for the build (and !exact::hasSimpleWinding for exact coverage): the
// test FORMAT.md defines, with the work whose answer is known skipped and the buffers kept from
// one shape to the next.

#include <cstddef>
#include <vector>

#include "core/quadratic_geometry.hpp"
#include "slughorn/curve.hpp"

namespace slughorn {

// A piece of one curve during the pair subdivision; it remembers whether it still holds the
// curve's start or end, where a neighbouring curve of the contour legitimately meets it.
struct CurvePiece {
	geometry::Quadratic curve;
	bool hasStart = true;
	bool hasEnd = true;
};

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

	// Sweep entry: a curve's box extent along the sweep axis and the other one, the upper ends
	// grown by the tolerance.
	struct Entry {
		double lo;
		double hiTolerant;
		double otherLo;
		double otherHiTolerant;
		std::size_t curve;
	};

	// The whole curves, as the first pieces of their pair tests.
	std::vector<CurvePiece> _curves;
	std::vector<geometry::Box> _boxes;
	std::vector<std::size_t> _contourStart;
	// regionWindingsUniform() scratch: the union of each contour's curve boxes (minX unused).
	std::vector<geometry::Box> _contourBoxes;
	std::vector<std::size_t> _next;
	std::vector<Entry> _entries;
	Curves _crossing;
};

} // namespace slughorn
