#include "slughorn/text_layout.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "bidi.hpp"
#include "line_breaks.hpp"
#include "slughorn/utf8.hpp"

namespace slughorn::text {

namespace {

// One paragraph (a line of the text between '\n's) as codepoints.
struct Paragraph {
	std::string_view text;           // its bytes
	std::size_t offset;              // of its first byte in the whole text
	std::vector<uint32_t> codepoints;
	std::vector<std::size_t> starts; // byte offset in `text` of each codepoint, then text.size()
};

// The paragraph of bytes [offset, offset + text.size()) of the text, whose codepoints (decoded
// once for the whole text) are `codepoints`.
Paragraph paragraphOf(std::string_view text, std::size_t offset, std::vector<uint32_t> codepoints) {
	Paragraph p{text, offset, std::move(codepoints), {}};
	std::size_t at = 0;

	p.starts.reserve(p.codepoints.size() + 1);

	for(const uint32_t c : p.codepoints) {
		p.starts.push_back(at);
		at += utf8Length(c);
	}

	p.starts.push_back(at);

	return p;
}

bool isRealScript(uint32_t script) {
	return script != SCRIPT_COMMON && script != SCRIPT_INHERITED && script != SCRIPT_UNKNOWN;
}

// A run of codepoints [first, last) with one level and one script.
struct Item {
	std::size_t first;
	std::size_t last;
	uint8_t level;
	uint32_t script;
};

// The runs of codepoints [first, last) at `levels` (one per codepoint of the range), given each
// codepoint's own script: within a stretch of one level, Common and Inherited characters take
// the script of the run they stand in (the one before them, or at its start the first one
// after), so spaces, digits and marks do not split runs.
std::vector<Item> itemize(const std::vector<uint8_t>& levels, const std::vector<uint32_t>& scripts, std::size_t first, std::size_t last) {
	std::vector<Item> items;

	for(std::size_t begin = first; begin < last;) {
		const uint8_t level = levels[begin - first];
		std::size_t end = begin;

		while(end < last && levels[end - first] == level) end++;

		const auto firstReal = std::find_if(scripts.begin() + std::ptrdiff_t(begin), scripts.begin() + std::ptrdiff_t(end), isRealScript);
		uint32_t current = firstReal == scripts.begin() + std::ptrdiff_t(end) ? SCRIPT_COMMON : *firstReal;
		const std::size_t firstItem = items.size();

		for(std::size_t i = begin; i < end; i++) {
			if(isRealScript(scripts[i])) current = scripts[i];

			if(items.size() == firstItem || items.back().script != current) items.push_back({i, i + 1, level, current});
			else items.back().last = i + 1;
		}

		begin = end;
	}

	return items;
}

Direction directionOf(uint8_t level) {
	return level % 2 ? Direction::RightToLeft : Direction::LeftToRight;
}

// The codepoint whose bytes hold `byte` (an offset in the paragraph).
std::size_t codepointAt(const Paragraph& p, std::size_t byte) {
	return std::size_t(std::upper_bound(p.starts.begin(), p.starts.end(), byte) - p.starts.begin()) - 1;
}

// Each codepoint's share of the paragraph's advance when shaped as one line (a cluster's
// advance goes to its first codepoint), and which codepoints start a cluster.
struct Measure {
	std::vector<double> advances;
	std::vector<bool> clusterStarts;
};

Measure measure(const Paragraph& p, const detail::Bidi& bidi, const std::vector<uint32_t>& scripts, const Shaper& shaper, bool vertical) {
	Measure m{std::vector<double>(p.codepoints.size(), 0.0), std::vector<bool>(p.codepoints.size(), false)};

	for(const Item& item : itemize(bidi.levels, scripts, 0, p.codepoints.size())) {
		const Run run{p.starts[item.first], p.starts[item.last], directionOf(item.level), item.script, vertical};

		for(const ShapedGlyph& g : shaper.shape(p.text, run)) {
			const std::size_t at = codepointAt(p, g.cluster);

			// A column's advances go down (negative y).
			m.advances[at] += vertical ? -g.yAdvance : g.xAdvance;
			m.clusterStarts[at] = true;
		}
	}

	return m;
}

// The lines of a paragraph as codepoint ranges [first, last): at mandatory breaks and, with a
// maximum width, greedily at the last break opportunity that fits (whitespace at a line's end
// then neither counts nor stays in the line); a cluster wider than the line on its own breaks
// between clusters.
std::vector<std::pair<std::size_t, std::size_t>> breakLines(const Paragraph& p, const detail::Bidi& bidi, const std::vector<uint32_t>& scripts,
	const Shaper& shaper, double maximumWidth, bool vertical) {
	const std::size_t n = p.codepoints.size();
	const std::vector<detail::BreakAfter> breaks = detail::lineBreaks(p.codepoints);
	const bool wraps = maximumWidth > 0;
	const Measure m = wraps ? measure(p, bidi, scripts, shaper, vertical) : Measure{};
	std::vector<std::pair<std::size_t, std::size_t>> lines;
	std::size_t start = 0;

	const auto push = [&](std::size_t first, std::size_t last, bool stripSpaces) {
		while(stripSpaces && last > first && bidi.trailingSpaces[last - 1]) last--;

		lines.emplace_back(first, last);
	};

	while(start < n) {
		double width = 0;
		std::size_t lastOpportunity = n;
		std::size_t end = n;
		bool wrapped = false;

		for(std::size_t i = start; i < n; i++) {
			if(wraps) {
				width += m.advances[i];

				if(i > start && !bidi.trailingSpaces[i] && width > maximumWidth) {
					wrapped = true;

					if(lastOpportunity < n) end = lastOpportunity + 1;
					else {
						// No opportunity on the line: break before the cluster that overflows.
						end = i;

						while(end > start + 1 && !m.clusterStarts[end]) end--;
					}

					break;
				}
			}

			// The break after the text's last codepoint is the paragraph's end, not a line.
			if(i + 1 < n && breaks[i] == detail::BreakAfter::Must) {
				end = i + 1;
				break;
			}

			if(breaks[i] == detail::BreakAfter::Allow) lastOpportunity = i;
		}

		// A mandatory break's separator (U+2028 and the like) draws nothing: it leaves the line with
		// its spaces. With a width, every line's end spaces go (they do not count against it).
		const bool mandatory = !wrapped && end < n;

		push(start, mandatory ? end - 1 : end, wraps || mandatory);
		start = end;
	}

	if(lines.empty()) lines.emplace_back(0, 0);

	return lines;
}

Line placeLine(const Paragraph& p, const detail::Bidi& bidi, const std::vector<uint32_t>& scripts, const Shaper& shaper, std::size_t first,
	std::size_t last, double baseline, canvas::TextAlignX align, bool vertical) {
	const std::vector<uint8_t> levels = detail::lineLevels(bidi, first, last);
	const std::vector<Item> items = itemize(levels, scripts, first, last);
	std::vector<uint8_t> itemLevels;

	for(const Item& item : items) itemLevels.push_back(item.level);

	// The line is its own shaping context: forms at a wrapped line's end are final ones.
	const std::size_t lineByte = p.starts[first];
	const std::string_view context = p.text.substr(lineByte, p.starts[last] - lineByte);
	Line line{{}, p.offset + lineByte, p.offset + p.starts[last], 0.0, baseline};
	double pen = 0;
	double rise = 0;

	// A column keeps the logical order: its runs stack top to bottom.
	std::vector<std::size_t> order = detail::visualOrder(itemLevels);

	if(vertical) {
		for(std::size_t i = 0; i < order.size(); i++) order[i] = i;
	}

	for(const std::size_t at : order) {
		const Item& item = items[at];
		const Run run{p.starts[item.first] - lineByte, p.starts[item.last] - lineByte, directionOf(item.level), item.script, vertical};

		for(const ShapedGlyph& g : shaper.shape(context, run)) {
			if(vertical) line.glyphs.push_back({g.glyphIndex, uint32_t(line.begin + g.cluster), baseline + pen, rise, g.xOffset, g.yOffset, g.font});
			else line.glyphs.push_back({g.glyphIndex, uint32_t(line.begin + g.cluster), pen, baseline + rise, g.xOffset, g.yOffset, g.font});

			pen += g.xAdvance;
			rise += g.yAdvance;
		}
	}

	// A column's length is how far its pen went down; aligning it moves it up.
	line.advance = vertical ? -rise : pen;

	const double shift = canvas::textAlignShift(line.advance, align);

	for(PlacedGlyph& g : line.glyphs) {
		if(vertical) g.y += shift;
		else g.x -= shift;
	}

	return line;
}

} // namespace

Layout layout(std::string_view utf8, const Shaper& shaper, const LayoutOptions& options) {
	if(!std::isfinite(options.lineHeight)) throw std::invalid_argument("slughorn::text::layout: line height " + std::to_string(options.lineHeight) + " is not finite");
	if(std::isnan(options.maximumWidth)) throw std::invalid_argument("slughorn::text::layout: maximum width is NaN");

	// Decoded once, so an error names the offset in the text the caller gave.
	const std::vector<uint32_t> codepoints = decodeUtf8(utf8);
	Layout result;
	std::size_t start = 0;
	auto next = codepoints.begin();

	while(start <= utf8.size()) {
		const std::size_t end = std::min(utf8.find('\n', start), utf8.size());
		const auto newline = std::find(next, codepoints.end(), uint32_t('\n'));
		// A CRLF line end draws no '\r'.
		const bool crlf = end > start && utf8[end - 1] == '\r';
		const Paragraph p = paragraphOf(utf8.substr(start, end - start - crlf), start, std::vector<uint32_t>(next, newline - crlf));
		const detail::Bidi bidi = detail::resolveBidi(p.codepoints, options.direction);
		std::vector<uint32_t> scripts(p.codepoints.size());

		for(std::size_t i = 0; i < scripts.size(); i++) scripts[i] = shaper.script(p.codepoints[i]);

		if(start == 0) result.direction = directionOf(bidi.baseLevel);

		for(const auto& [first, last] : breakLines(p, bidi, scripts, shaper, options.maximumWidth, options.vertical)) {
			// Lines go down, columns right.
			const double baseline = (options.vertical ? 1.0 : -1.0) * double(result.lines.size()) * options.lineHeight;

			result.lines.push_back(placeLine(p, bidi, scripts, shaper, first, last, baseline, options.align, options.vertical));
		}

		start = end + 1;
		next = newline == codepoints.end() ? newline : newline + 1;
	}

	return result;
}

} // namespace slughorn::text
