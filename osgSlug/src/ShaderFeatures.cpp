#include "ShaderFeatures.hpp"

#include <cstddef>

namespace osgSlug::shaders {

Features featuresOf(const slughorn::CompositeShape& composite, const slughorn::Atlas& atlas, const std::vector<uint32_t>& shapeIndices, bool subdivided, bool colorGradient) {
	Features f;

	f.subdivided = subdivided;
	f.colorGradient = colorGradient;

	for(std::size_t i = 0; i < composite.layers.size(); i++) {
		const slughorn::Layer& layer = composite.layers[i];
		const uint32_t index = i < shapeIndices.size() ? shapeIndices[i] : NO_SHAPE;
		const slughorn::Shape* shape = index != NO_SHAPE ? &atlas.shapes()[index] : nullptr;

		f.effects = f.effects || layer.effectId != 0;

		if(!shape || shape->empty()) continue;

		f.gradients = f.gradients || layer.gradientId != 0;

		// An unknown id draws nothing (the layer record refuses it).
		if(layer.gradientId != 0 && layer.gradientId <= atlas.gradients().size()) {
			const slughorn::GradientInfo& gradient = atlas.gradients()[layer.gradientId - 1];

			f.spread = f.spread || gradient.spread != slughorn::GradientInfo::Spread::Pad;
			f.focal = f.focal || gradient.offCenter();
		}

		f.overlaps = f.overlaps || shape->windingOverlaps;
		f.evenOdd = f.evenOdd || shape->fillRule == slughorn::FillRule::EvenOdd;
		f.cells = f.cells || shape->bandCells;
		f.indirect = f.indirect || shape->bandIndirectX || shape->bandIndirectY;
	}

	return f;
}

bool applyFeatures(osg::StateSet& stateSet, const Features& features) {
	bool changed = false;
	const auto apply = [&](const char* define, bool on) {
		if(on == (stateSet.getDefinePair(define) != nullptr)) return;

		if(on) stateSet.setDefine(define);
		else stateSet.removeDefine(define);

		changed = true;
	};

	apply("OSGSLUG_OVERLAPS", features.overlaps);
	apply("OSGSLUG_EVEN_ODD", features.evenOdd);
	apply("OSGSLUG_GRADIENTS", features.gradients);
	apply("OSGSLUG_SPREAD", features.spread);
	apply("OSGSLUG_FOCAL", features.focal);
	apply("OSGSLUG_CELLS", features.cells);
	apply("OSGSLUG_INDIRECT", features.indirect);
	apply("OSGSLUG_EFFECTS", features.effects);
	apply("OSGSLUG_SUBDIVIDED", features.subdivided);
	apply("OSGSLUG_COLOR_GRADIENT", features.colorGradient);

	return changed;
}

} // namespace osgSlug::shaders
