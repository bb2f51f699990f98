// importSvg: XML parsed by pugixml, then the document's ids and style sheets collected, the root
// viewport mapped to em-space, the tree walked, and the file's composites registered.

#include "slughorn/svg.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <pugixml.hpp>

#include "slughorn/canvas.hpp"
#include "svg/length_value.hpp"
#include "svg/source_lines.hpp"
#include "svg/tree_walker.hpp"
#include "svg/viewport.hpp"

namespace slughorn::svg {

namespace {

// The viewport when the root has neither width/height nor a viewBox (a warning says so).
constexpr double DEFAULT_VIEWPORT = 100;

void collect(const pugi::xml_node& node, ElementIds& ids, StyleSheet& sheet, const Reporter& reporter) {
	for(const pugi::xml_node& child : node.children()) {
		if(child.type() != pugi::node_element) continue;

		if(const char* id = child.attribute("id").value(); *id && !ids.emplace(id, child).second)
			reporter.warn(child, "repeated id; references go to the first");

		if(std::string_view(child.name()) == "style") {
			const std::string_view type = child.attribute("type").value();

			if(!type.empty() && type != "text/css") {
				reporter.warn(child, "style sheet type '" + std::string(type) + "' is not supported; skipped");
			} else {
				std::vector<std::string> unsupported;

				sheet.add(child.text().get(), unsupported);

				// CDATA sections are children of their own.
				for(const pugi::xml_node& part : child.children()) {
					if(part.type() == pugi::node_cdata) sheet.add(part.value(), unsupported);
				}

				for(const std::string& u : unsupported) reporter.warn(child, "selector or rule '" + u + "' is not supported; skipped");
			}
		}

		collect(child, ids, sheet, reporter);
	}
}

// A composite key not yet in the atlas: `stem`, else stem_2, stem_3, ...
std::string freeCompositeKey(const Atlas& atlas, const std::string& stem) {
	if(!atlas.getComposite(stem)) return stem;

	for(uint32_t n = 2;; n++) {
		const std::string key = stem + "_" + std::to_string(n);

		if(!atlas.getComposite(key)) return key;
	}
}

} // namespace

ImportResult importSvg(Atlas& atlas, std::string_view text, const std::string& name, const std::string& stem) {
	pugi::xml_document document;
	// No entity expansion beyond XML's five, no DTD processing, no network: pugixml has none.
	const pugi::xml_parse_result parsed =
		document.load_buffer(text.data(), text.size(), pugi::parse_default | pugi::parse_ws_pcdata_single, pugi::encoding_utf8);
	const SourceLines lines(text);

	if(!parsed) {
		throw std::runtime_error(name + ":" + std::to_string(lines.lineOf(parsed.offset)) + ": malformed XML: " +
			parsed.description());
	}

	const pugi::xml_node root = document.document_element();

	if(std::string_view(root.name()) != "svg")
		throw std::runtime_error(name + ": the root element is <" + std::string(root.name()) + ">, not <svg>");

	ImportResult result;
	const Reporter reporter{name, lines, result.warnings};
	const std::optional<ViewBox> box = parseViewBox(root.attribute("viewBox").value());

	if(root.attribute("viewBox") && !box) reporter.warn(root, "malformed viewBox ignored");

	// The viewport: width and height (percentages of the viewBox), else the viewBox's size.
	const auto side = [&](const char* attribute, double fromBox) -> double {
		const pugi::xml_attribute a = root.attribute(attribute);
		const double fallback = box ? fromBox : DEFAULT_VIEWPORT;

		if(!a) return fallback;

		const std::optional<double> v = parseLength(a.value(), fallback);

		if(!v) {
			reporter.warn(root, std::string("malformed ") + attribute + " '" + a.value() + "' ignored");
			return fallback;
		}

		return *v;
	};

	result.width = side("width", box ? box->width : 0);
	result.height = side("height", box ? box->height : 0);

	if(!box && !root.attribute("width") && !root.attribute("height"))
		reporter.warn(root, "no viewBox, width or height: the viewport is taken as 100 x 100");

	if(!(result.width > 0) || !(result.height > 0) || !std::isfinite(result.width) || !std::isfinite(result.height))
		throw std::runtime_error(name + ": the viewport is empty (width and height must be positive)");

	// px (y down) -> em (y up, 1 em = the viewport's width, origin at its lower-left corner).
	Affine ctm{1 / result.width, 0, 0, -1 / result.width, 0, result.height / result.width};

	if(box) {
		const std::optional<Affine> fit = viewBoxTransform(*box, result.width, result.height,
			root.attribute("preserveAspectRatio").value());

		if(fit) ctm = ctm * *fit;
		else reporter.warn(root, "malformed preserveAspectRatio ignored");
	}

	ElementIds ids;
	StyleSheet sheet;

	collect(document, ids, sheet, reporter);

	const std::string key = freeCompositeKey(atlas, stem);
	canvas::Canvas canvas(atlas, KeyIterator(key + "/shape"));
	TreeWalker walker(canvas, ids, sheet, reporter, result.width, result.height);

	walker.drawRoot(root, ctm);

	CompositeShape composite;

	composite.layers = walker.layers();
	composite.advance = 1;
	atlas.addComposite(key, composite);
	result.key = key;

	for(const ElementLayers& e : walker.elements()) {
		const std::string elementKey = key + "#" + e.id;

		if(atlas.getComposite(elementKey)) continue;

		CompositeShape part;

		part.layers.assign(walker.layers().begin() + std::ptrdiff_t(e.begin), walker.layers().begin() + std::ptrdiff_t(e.end));
		part.advance = 1;
		atlas.addComposite(elementKey, std::move(part));
		result.elementKeys.push_back(elementKey);
	}

	return result;
}

ImportResult importSvgFile(Atlas& atlas, const std::string& path) {
	std::ifstream in(path, std::ios::binary);

	if(!in) throw std::runtime_error(path + ": cannot open the file");

	std::ostringstream text;

	text << in.rdbuf();

	if(in.bad()) throw std::runtime_error(path + ": cannot read the file");

	return importSvg(atlas, text.str(), path, std::filesystem::path(path).stem().string());
}

} // namespace slughorn::svg
