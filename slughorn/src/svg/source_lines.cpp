// SourceLines: the start offset of every line, searched by bisection.

#include "svg/source_lines.hpp"

#include <algorithm>

namespace slughorn::svg {

SourceLines::SourceLines(std::string_view text) {
	_starts.push_back(0);

	for(std::size_t i = 0; i < text.size(); i++) {
		if(text[i] == '\n') _starts.push_back(i + 1);
	}
}

std::size_t SourceLines::lineOf(std::ptrdiff_t offset) const {
	const std::size_t at = offset < 0 ? 0 : static_cast<std::size_t>(offset);

	return static_cast<std::size_t>(std::upper_bound(_starts.begin(), _starts.end(), at) - _starts.begin());
}

} // namespace slughorn::svg
