// Path data: a command letter, then argument groups; a group without a letter repeats the
// command (after a moveto, as lineto).

#include "svg/path_data.hpp"

#include "svg/elliptical_arc.hpp"
#include "svg/number_scanner.hpp"

namespace slughorn::svg {

namespace {

// Numbers each command takes per repetition (0 for closepath).
int argumentCount(char upper) {
	switch(upper) {
	case 'M':
	case 'L':
	case 'T': return 2;
	case 'H':
	case 'V': return 1;
	case 'C': return 6;
	case 'S':
	case 'Q': return 4;
	case 'A': return 7;
	case 'Z': return 0;
	default: return -1;
	}
}

char toUpper(char c) {
	return c >= 'a' && c <= 'z' ? char(c - 'a' + 'A') : c;
}

bool isLetter(char c) {
	return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z');
}

// The parser's state between commands.
struct Pen {
	double x = 0, y = 0;           // current point
	double startX = 0, startY = 0; // current sub-path's start
	double controlX = 0, controlY = 0; // last control point, for S and T
	char previous = 0;             // last command (upper case)
};

} // namespace

std::optional<PathDataError> parsePathData(std::string_view d, canvas::Path& path) {
	NumberScanner scan(d);
	Pen pen;
	char command = 0;

	scan.skipSpaces();

	while(!scan.atEnd()) {
		const std::size_t at = scan.position();

		if(isLetter(scan.peek())) {
			command = scan.peek();

			if(argumentCount(toUpper(command)) < 0)
				return PathDataError{at, std::string("unknown command '") + command + "'"};

			scan.advance();
			scan.skipSpaces();
		} else if(command == 0) {
			return PathDataError{at, "path data must start with a moveto (M or m)"};
		} else if(toUpper(command) == 'Z') {
			return PathDataError{at, "a number after closepath"};
		}

		if(pen.previous == 0 && toUpper(command) != 'M')
			return PathDataError{at, "path data must start with a moveto (M or m)"};

		const char upper = toUpper(command);
		const bool relative = command != upper;
		const int count = argumentCount(upper);
		double v[7];

		for(int i = 0; i < count; i++) {
			const std::size_t argumentAt = scan.position();
			// The arc's flags (arguments 4 and 5) are single digits that may touch the next number.
			const bool isFlag = upper == 'A' && (i == 3 || i == 4);

			if(isFlag) {
				const std::optional<bool> f = scan.flag();

				if(!f) return PathDataError{argumentAt, "expected an arc flag (0 or 1)"};

				v[i] = *f ? 1 : 0;
			} else {
				const std::optional<double> n = scan.number();

				if(!n) return PathDataError{argumentAt, std::string("expected a number for '") + command + "'"};

				v[i] = *n;
			}

			scan.skipSeparators();
		}

		const double ox = relative ? pen.x : 0;
		const double oy = relative ? pen.y : 0;
		double controlX = pen.x, controlY = pen.y;

		switch(upper) {
		case 'M':
			pen.x = pen.startX = v[0] + ox;
			pen.y = pen.startY = v[1] + oy;
			path.moveTo(cv(pen.x), cv(pen.y));
			// Further pairs are lines.
			command = relative ? 'l' : 'L';
			break;
		case 'L':
			pen.x = v[0] + ox;
			pen.y = v[1] + oy;
			path.lineTo(cv(pen.x), cv(pen.y));
			break;
		case 'H':
			pen.x = v[0] + ox;
			path.lineTo(cv(pen.x), cv(pen.y));
			break;
		case 'V':
			pen.y = v[0] + oy;
			path.lineTo(cv(pen.x), cv(pen.y));
			break;
		case 'C':
		case 'S': {
			double c1x = 2 * pen.x - pen.controlX, c1y = 2 * pen.y - pen.controlY;
			const double* rest = v;

			if(upper == 'C') {
				c1x = v[0] + ox;
				c1y = v[1] + oy;
				rest = v + 2;
			} else if(pen.previous != 'C' && pen.previous != 'S') {
				c1x = pen.x;
				c1y = pen.y;
			}

			controlX = rest[0] + ox;
			controlY = rest[1] + oy;
			pen.x = rest[2] + ox;
			pen.y = rest[3] + oy;
			path.bezierTo(cv(c1x), cv(c1y), cv(controlX), cv(controlY), cv(pen.x), cv(pen.y));
			break;
		}
		case 'Q':
		case 'T': {
			const double* rest = v;

			if(upper == 'Q') {
				controlX = v[0] + ox;
				controlY = v[1] + oy;
				rest = v + 2;
			} else if(pen.previous == 'Q' || pen.previous == 'T') {
				controlX = 2 * pen.x - pen.controlX;
				controlY = 2 * pen.y - pen.controlY;
			}

			pen.x = rest[0] + ox;
			pen.y = rest[1] + oy;
			path.quadTo(cv(controlX), cv(controlY), cv(pen.x), cv(pen.y));
			break;
		}
		case 'A': {
			const double x = v[5] + ox;
			const double y = v[6] + oy;

			appendEllipticalArc(path, pen.x, pen.y, v[0], v[1], v[2], v[3] != 0, v[4] != 0, x, y);
			pen.x = x;
			pen.y = y;
			break;
		}
		default: // 'Z'
			path.closePath();
			pen.x = pen.startX;
			pen.y = pen.startY;
			break;
		}

		pen.controlX = controlX;
		pen.controlY = controlY;
		pen.previous = upper;
		scan.skipSpaces();
	}

	return std::nullopt;
}

} // namespace slughorn::svg
