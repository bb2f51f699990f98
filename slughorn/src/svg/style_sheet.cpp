// CSS parsing kept to what SVG documents use: comments stripped, at-rules skipped (reported),
// rules split into selector lists and declaration blocks.

#include "svg/style_sheet.hpp"

#include <algorithm>
#include <optional>

#include "svg/number_scanner.hpp"

namespace slughorn::svg {

namespace {

constexpr uint32_t ID_WEIGHT = 1u << 16;
constexpr uint32_t CLASS_WEIGHT = 1u << 8;

std::string lower(std::string_view s) {
	std::string out(s);

	for(char& c : out) c = (c >= 'A' && c <= 'Z') ? char(c - 'A' + 'a') : c;

	return out;
}

std::string withoutComments(std::string_view css) {
	std::string out;

	for(std::size_t i = 0; i < css.size(); i++) {
		if(css[i] == '/' && i + 1 < css.size() && css[i + 1] == '*') {
			const std::size_t end = css.find("*/", i + 2);

			if(end == std::string_view::npos) break;

			i = end + 1;
			out += ' ';
			continue;
		}

		out += css[i];
	}

	return out;
}

bool isNameChar(char c) {
	return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' || c == '_' ||
		static_cast<unsigned char>(c) >= 0x80;
}

// A compound selector, or nothing when it uses more than types, classes, ids and `*`.
std::optional<Selector> parseSelector(std::string_view text) {
	text = trim(text);

	if(text.empty()) return std::nullopt;

	Selector s;
	std::size_t i = 0;

	if(text[0] == '*') {
		i = 1;
	} else {
		while(i < text.size() && isNameChar(text[i])) i++;

		s.type = std::string(text.substr(0, i));
	}

	while(i < text.size()) {
		const char kind = text[i++];
		const std::size_t start = i;

		while(i < text.size() && isNameChar(text[i])) i++;

		if(i == start) return std::nullopt;

		const std::string name(text.substr(start, i - start));

		if(kind == '.') s.classes.push_back(name);
		else if(kind == '#') s.ids.push_back(name);
		else return std::nullopt;
	}

	s.specificity = uint32_t(s.ids.size()) * ID_WEIGHT + uint32_t(s.classes.size()) * CLASS_WEIGHT + (s.type.empty() ? 0u : 1u);

	return s;
}

bool hasClass(std::string_view classList, std::string_view name) {
	std::size_t i = 0;

	while(i < classList.size()) {
		while(i < classList.size() && isSpace(classList[i])) i++;

		const std::size_t start = i;

		while(i < classList.size() && !isSpace(classList[i])) i++;

		if(classList.substr(start, i - start) == name) return true;
	}

	return false;
}

} // namespace

std::vector<Declaration> parseDeclarations(std::string_view text) {
	std::vector<Declaration> out;
	std::size_t start = 0;

	while(start <= text.size()) {
		std::size_t end = text.find(';', start);

		if(end == std::string_view::npos) end = text.size();

		const std::string_view item = text.substr(start, end - start);
		const std::size_t colon = item.find(':');

		if(colon != std::string_view::npos) {
			Declaration d;
			std::string_view value = trim(item.substr(colon + 1));
			const std::size_t bang = value.rfind('!');

			if(bang != std::string_view::npos && lower(trim(value.substr(bang + 1))) == "important") {
				d.important = true;
				value = trim(value.substr(0, bang));
			}

			d.name = lower(trim(item.substr(0, colon)));
			d.value = std::string(value);

			if(!d.name.empty() && !d.value.empty()) out.push_back(std::move(d));
		}

		start = end + 1;
	}

	return out;
}

bool Selector::matches(std::string_view elementType, std::string_view id, std::string_view classList) const {
	if(!type.empty() && type != elementType) return false;

	for(const std::string& i : ids) {
		if(i != id) return false;
	}

	for(const std::string& c : classes) {
		if(!hasClass(classList, c)) return false;
	}

	return true;
}

void StyleSheet::add(std::string_view source, std::vector<std::string>& unsupported) {
	const std::string css = withoutComments(source);
	std::size_t i = 0;

	while(i < css.size()) {
		const std::size_t open = css.find('{', i);

		if(open == std::string::npos) break;

		// The block's end, counting nested braces (at-rules such as @media nest them).
		std::size_t close = open + 1;

		for(int depth = 1; close < css.size() && depth > 0; close++) {
			if(css[close] == '{') depth++;
			else if(css[close] == '}') depth--;
		}

		const std::string_view prelude = trim(std::string_view(css).substr(i, open - i));
		const std::string_view body = std::string_view(css).substr(open + 1, close - open - 2 < css.size() ? close - open - 2 : 0);

		i = close;

		if(!prelude.empty() && prelude.front() == '@') {
			unsupported.emplace_back(prelude);
			continue;
		}

		const std::vector<Declaration> declarations = parseDeclarations(body);
		std::size_t start = 0;

		while(start <= prelude.size()) {
			std::size_t comma = prelude.find(',', start);

			if(comma == std::string_view::npos) comma = prelude.size();

			const std::string_view text = prelude.substr(start, comma - start);
			const std::optional<Selector> selector = parseSelector(text);

			if(selector) _rules.push_back({*selector, declarations, _rules.size()});
			else unsupported.emplace_back(trim(text));

			start = comma + 1;
		}
	}
}

std::vector<const StyleRule*> StyleSheet::matching(std::string_view type, std::string_view id, std::string_view classList) const {
	std::vector<const StyleRule*> out;

	for(const StyleRule& rule : _rules) {
		if(rule.selector.matches(type, id, classList)) out.push_back(&rule);
	}

	std::stable_sort(out.begin(), out.end(), [](const StyleRule* a, const StyleRule* b) {
		return a->selector.specificity < b->selector.specificity;
	});

	return out;
}

} // namespace slughorn::svg
