#include "line_breaks.hpp"

#include <mutex>

#include <linebreak.h>

namespace slughorn::text::detail {

std::vector<BreakAfter> lineBreaks(const std::vector<uint32_t>& codepoints) {
	// libunibreak's tables are set up once per process.
	static std::once_flag initialized;

	std::call_once(initialized, init_linebreak);

	std::vector<char> raw(codepoints.size());
	std::vector<BreakAfter> breaks(codepoints.size(), BreakAfter::Never);

	if(codepoints.empty()) return breaks;

	set_linebreaks_utf32(codepoints.data(), codepoints.size(), nullptr, raw.data());

	for(std::size_t i = 0; i < raw.size(); i++) {
		if(raw[i] == LINEBREAK_MUSTBREAK) breaks[i] = BreakAfter::Must;
		else if(raw[i] == LINEBREAK_ALLOWBREAK) breaks[i] = BreakAfter::Allow;
	}

	return breaks;
}

} // namespace slughorn::text::detail
