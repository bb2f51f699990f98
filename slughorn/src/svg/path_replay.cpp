// Path replay: the Path API's own commands, so the Path does the baking.

#include "svg/path_replay.hpp"

namespace slughorn::svg {

void appendSegment(canvas::Path& out, const canvas::PathSegment& s, bool start) {
	const canvas::PathPoint* p = s.points;

	if(start) out.moveTo(cv(p[0].x), cv(p[0].y));

	switch(s.kind) {
	case canvas::PathSegment::Kind::Line: out.lineTo(cv(p[1].x), cv(p[1].y)); break;
	case canvas::PathSegment::Kind::Quadratic: out.quadTo(cv(p[1].x), cv(p[1].y), cv(p[2].x), cv(p[2].y)); break;
	case canvas::PathSegment::Kind::Cubic:
		out.bezierTo(cv(p[1].x), cv(p[1].y), cv(p[2].x), cv(p[2].y), cv(p[3].x), cv(p[3].y));
		break;
	}
}

canvas::Path transformedPath(const canvas::Path& path, const Affine& transform) {
	canvas::Path out;

	out.setTransform(transform.toMatrix());

	for(const canvas::SubPath& sub : path.subPaths()) {
		for(std::size_t i = 0; i < sub.segments.size(); i++) appendSegment(out, sub.segments[i], i == 0);

		if(sub.closed && !sub.segments.empty()) out.closePath();
	}

	return out;
}

} // namespace slughorn::svg
