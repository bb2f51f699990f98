#pragma once

// Copying path geometry segment by segment: through a transform (user space to em-space, exact
// for lines, quadratics and cubics since affine maps keep Bézier control points), or as cut
// pieces (dashes).

#include "slughorn/path.hpp"
#include "svg/affine.hpp"

namespace slughorn::svg {

// Appends `segment` to `out` (through out's CTM), starting a sub-path at its start when `start`.
void appendSegment(canvas::Path& out, const canvas::PathSegment& segment, bool start);

// `path`'s sub-paths mapped by `transform` (closed ones stay closed).
canvas::Path transformedPath(const canvas::Path& path, const Affine& transform);

} // namespace slughorn::svg
