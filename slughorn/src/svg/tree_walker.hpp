#pragma once

// The element walk: the cascade, transforms and viewports down the tree, <use> instances, and
// each shape's fill and stroke committed through a Canvas as layers.

#include <cstddef>
#include <string>
#include <vector>

#include <pugixml.hpp>

#include "slughorn/canvas.hpp"
#include "slughorn/layer.hpp"
#include "svg/affine.hpp"
#include "svg/gradient_paint.hpp"
#include "svg/source_lines.hpp"
#include "svg/style_cascade.hpp"
#include "svg/style_sheet.hpp"

namespace slughorn::svg {

// Most layers and element visits one document may produce: <use> can nest instances
// exponentially, and a document over these limits stops drawing there (with a warning).
inline constexpr std::size_t MAX_LAYERS = 100000;
inline constexpr std::size_t MAX_VISITS = 1000000;

// Where and what to report, for messages "<file>:<line>: <element>[ id='..']: what".
struct Reporter {
	const std::string& file;
	const SourceLines& lines;
	std::vector<std::string>& warnings;

	void warn(const pugi::xml_node& node, const std::string& what) const;
};

// The layers drawn for one element with an id (a half-open range of TreeWalker::layers()).
struct ElementLayers {
	std::string id;
	std::size_t begin = 0;
	std::size_t end = 0;
};

class TreeWalker {
public:
	TreeWalker(canvas::Canvas& canvas, const ElementIds& ids, const StyleSheet& sheet, const Reporter& reporter,
		double viewportWidth, double viewportHeight);

	// Draws the root <svg> element and its content; `ctm` maps its user space to em-space.
	void drawRoot(const pugi::xml_node& svg, const Affine& ctm);

	const std::vector<Layer>& layers() const noexcept { return _layers; }
	const std::vector<ElementLayers>& elements() const noexcept { return _elements; }

private:
	struct State {
		ComputedStyle style;
		Affine ctm;
		double opacity = 1; // the product of the ancestors' opacity (group opacity, per layer)
		int useDepth = 0;
		bool instanced = false; // inside a <use> instance (ids there name the referenced element)
	};

	void draw(const pugi::xml_node& node, const State& parent);
	// The element's own content once its style and transform are known.
	void drawContent(const pugi::xml_node& node, const State& state);
	void drawChildren(const pugi::xml_node& node, const State& state);
	void drawUse(const pugi::xml_node& node, const State& state);
	void paint(const pugi::xml_node& node, const canvas::Path& user, const State& state);
	// Commits one fill (the shape outline or a stroke outline) with `paintSpec`.
	void commit(const pugi::xml_node& node, const canvas::Path& userOutline, FillRule rule, const Paint& paintSpec,
		double alpha, const BoundingBox& box, const State& state);
	void reportAttributes(const pugi::xml_node& node) const;
	bool overBudget(const pugi::xml_node& node);

	canvas::Canvas& _canvas;
	const ElementIds& _ids;
	const StyleSheet& _sheet;
	const Reporter& _reporter;
	double _viewportWidth;
	double _viewportHeight;
	std::vector<Layer> _layers;
	std::vector<ElementLayers> _elements;
	std::vector<const void*> _activeUses;
	std::size_t _visits = 0;
	bool _budgetReported = false;
};

} // namespace slughorn::svg
