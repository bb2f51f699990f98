#pragma once

// Byte offsets into an SVG file as 1-based line numbers, for messages.

#include <cstddef>
#include <string_view>
#include <vector>

namespace slughorn::svg {

class SourceLines {
public:
	explicit SourceLines(std::string_view text);

	// The line holding byte `offset` (offsets past the end give the last line).
	std::size_t lineOf(std::ptrdiff_t offset) const;

private:
	std::vector<std::size_t> _starts;
};

} // namespace slughorn::svg
