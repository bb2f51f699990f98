#pragma once

// A text::Shaper for tests and the layout fuzzer: one glyph per codepoint (glyph index =
// codepoint, cluster = byte offset), `advance` ems wide (combining marks U+0300..U+036F: 0),
// right-to-left runs reversed as HarfBuzz gives them, vertical runs going down `advance` ems a
// glyph (in logical order); scripts Latin (ASCII letters), Hebrew,
// Arabic, Inherited (the marks), Common (the rest). Records the runs it shapes, and throws
// std::logic_error for a run outside its context or without a direction.

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include <slughorn/text_layout.hpp>
#include <slughorn/utf8.hpp>

namespace slughorn::test {

class CodepointShaper: public text::Shaper {
public:
	explicit CodepointShaper(double advance = 0.5): _advance(advance) {}

	static bool isMark(uint32_t c) { return c >= 0x0300 && c <= 0x036F; }

	uint32_t script(uint32_t c) const override {
		if(c >= 0x0590 && c <= 0x05FF) return text::scriptTag('H', 'e', 'b', 'r');
		if(c >= 0x0600 && c <= 0x06FF) return text::scriptTag('A', 'r', 'a', 'b');
		if(isMark(c)) return text::SCRIPT_INHERITED;
		if((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z')) return text::scriptTag('L', 'a', 't', 'n');

		return text::SCRIPT_COMMON;
	}

	std::vector<text::ShapedGlyph> shape(std::string_view context, const text::Run& run) const override {
		if(run.begin > run.end || run.end > context.size() || run.direction == text::Direction::Auto)
			throw std::logic_error("CodepointShaper: a run outside its context or without a direction");

		runs.push_back({std::string(context.substr(run.begin, run.end - run.begin)), run});

		std::vector<text::ShapedGlyph> glyphs;
		std::size_t at = run.begin;

		for(const uint32_t c : decodeUtf8(context.substr(run.begin, run.end - run.begin))) {
			const double advance = isMark(c) ? 0.0 : _advance;

			glyphs.push_back({c, uint32_t(at), run.vertical ? 0.0 : advance, run.vertical ? -advance : 0.0, 0, 0, 0});
			at += utf8Length(c);
		}

		if(run.direction == text::Direction::RightToLeft && !run.vertical) std::reverse(glyphs.begin(), glyphs.end());

		return glyphs;
	}

	struct Shaped {
		std::string text;
		text::Run run;
	};

	mutable std::vector<Shaped> runs;

private:
	double _advance;
};

} // namespace slughorn::test
