#include "line_breaks.hpp"

#include <algorithm>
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

	// libunibreak reads 0xFFFF as its end of string (EOS), so a U+FFFF in the text stopped its walk
	// short of the length it was given (an assertion). U+FFFE, the other noncharacter of the plane,
	// has the same line-breaking class (XX, unassigned): breaks come out as they would for U+FFFF.
	std::vector<uint32_t> text(codepoints);

	std::replace(text.begin(), text.end(), uint32_t(0xFFFF), uint32_t(0xFFFE));
	set_linebreaks_utf32(text.data(), text.size(), nullptr, raw.data());

	for(std::size_t i = 0; i < raw.size(); i++) {
		if(raw[i] == LINEBREAK_MUSTBREAK) breaks[i] = BreakAfter::Must;
		else if(raw[i] == LINEBREAK_ALLOWBREAK) breaks[i] = BreakAfter::Allow;
	}

	return breaks;
}

} // namespace slughorn::text::detail
