#pragma once

// SVG test documents: a body wrapped in an <svg> root, imported into a fresh atlas, and the
// world-space (em) curves of what it drew.

#include <string>

#include <gtest/gtest.h>

#include <slughorn/atlas.hpp>
#include <slughorn/svg.hpp>

namespace slughorn::test {

struct ImportedSvg {
	Atlas atlas;
	svg::ImportResult result;

	const CompositeShape& composite(const std::string& key = "") const {
		const CompositeShape* c = atlas.getComposite(key.empty() ? result.key : Key(key));

		if(!c) throw std::out_of_range("no composite " + key);

		return *c;
	}

	// The curves of one layer in em-space (the shape's curves placed by its transform).
	Curves layerCurves(const Layer& layer) const {
		Curves out;

		for(const Curves& contour : atlas.getShapeContours(layer.key)) {
			for(Curve c : contour) {
				c.x1 += layer.transform.x, c.x2 += layer.transform.x, c.x3 += layer.transform.x;
				c.y1 += layer.transform.y, c.y2 += layer.transform.y, c.y3 += layer.transform.y;
				out.push_back(c);
			}
		}

		return out;
	}

	Curves layerCurves(std::size_t index) const { return layerCurves(composite().layers.at(index)); }
};

// Imports `document` as is, named "test.svg", keyed "test".
inline ImportedSvg importDocument(const std::string& document) {
	ImportedSvg out;

	out.result = svg::importSvg(out.atlas, document, "test.svg", "test");

	return out;
}

// Imports `body` inside a 100 x 100 viewBox (1 em = 100 user units, em y = 1 - y / 100).
inline ImportedSvg importBody(const std::string& body, const std::string& root = "viewBox=\"0 0 100 100\"") {
	return importDocument("<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:xlink=\"http://www.w3.org/1999/xlink\" " + root +
		">\n" + body + "\n</svg>\n");
}

// Both curve lists equal within `tolerance` (em), in order.
inline void expectSameCurves(const Curves& a, const Curves& b, double tolerance = 1e-6) {
	ASSERT_EQ(a.size(), b.size());

	for(std::size_t i = 0; i < a.size(); i++) {
		EXPECT_NEAR(a[i].x1, b[i].x1, tolerance) << "curve " << i;
		EXPECT_NEAR(a[i].y1, b[i].y1, tolerance) << "curve " << i;
		EXPECT_NEAR(a[i].x2, b[i].x2, tolerance) << "curve " << i;
		EXPECT_NEAR(a[i].y2, b[i].y2, tolerance) << "curve " << i;
		EXPECT_NEAR(a[i].x3, b[i].x3, tolerance) << "curve " << i;
		EXPECT_NEAR(a[i].y3, b[i].y3, tolerance) << "curve " << i;
	}
}

// True when some warning contains `fragment`.
inline bool warned(const ImportedSvg& svg, const std::string& fragment) {
	for(const std::string& w : svg.result.warnings) {
		if(w.find(fragment) != std::string::npos) return true;
	}

	return false;
}

} // namespace slughorn::test
