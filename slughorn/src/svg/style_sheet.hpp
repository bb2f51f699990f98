#pragma once

// CSS as SVG uses it: declaration lists (the style attribute) and <style> sheets whose rules
// have type, class and id selectors (compound, comma-separated lists; the universal `*`).

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace slughorn::svg {

// One `name: value` (the name lower-cased, the value trimmed, !important split off).
struct Declaration {
	std::string name;
	std::string value;
	bool important = false;
};

// The declarations of "a: b; c: d" (malformed ones are skipped, as CSS says).
std::vector<Declaration> parseDeclarations(std::string_view text);

// A compound selector: an optional type (empty = any), classes and ids that must all match.
struct Selector {
	std::string type;
	std::vector<std::string> classes;
	std::vector<std::string> ids;
	// CSS specificity packed as ids * 2^16 + classes * 2^8 + types.
	uint32_t specificity = 0;

	bool matches(std::string_view elementType, std::string_view id, std::string_view classList) const;
};

struct StyleRule {
	Selector selector;
	std::vector<Declaration> declarations;
	// Position in the document's sheets (later rules win at equal specificity).
	std::size_t order = 0;
};

// Every rule of every <style> element of a document, in order.
class StyleSheet {
public:
	// Adds the rules of `css`; each selector or at-rule that is not supported is appended to
	// `unsupported` (as written) and its rule skipped for that selector.
	void add(std::string_view css, std::vector<std::string>& unsupported);

	// The rules that match an element, in cascade order (specificity, then order).
	std::vector<const StyleRule*> matching(std::string_view type, std::string_view id, std::string_view classList) const;

	bool empty() const noexcept { return _rules.empty(); }

private:
	std::vector<StyleRule> _rules;
};

} // namespace slughorn::svg
