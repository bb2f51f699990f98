#pragma once

// Field-by-field comparison of two built atlases, for the serialization tests.

#include <gtest/gtest.h>

#include <slughorn/atlas.hpp>

namespace slughorn::test {

inline void expectSameAtlas(const Atlas& a, const Atlas& b) {
	EXPECT_TRUE(b.is_built());
	EXPECT_EQ(a.width(), b.width());
	ASSERT_EQ(a.shapes().size(), b.shapes().size());

	for(std::size_t i = 0; i < a.shapes().size(); i++) EXPECT_EQ(a.shapes()[i], b.shapes()[i]) << "shape " << a.shapes()[i].key;

	EXPECT_EQ(a.compositeKeys(), b.compositeKeys());

	for(const Key& key : a.compositeKeys()) {
		ASSERT_NE(b.getComposite(key), nullptr) << key;
		EXPECT_EQ(*a.getComposite(key), *b.getComposite(key)) << key;
	}

	EXPECT_EQ(a.gradients(), b.gradients());
	EXPECT_EQ(a.getPackingStats(), b.getPackingStats());
	EXPECT_EQ(a.getCurveTextureData(), b.getCurveTextureData());
	EXPECT_EQ(a.getBandTextureData(), b.getBandTextureData());
	EXPECT_EQ(a.getGradientTextureData(), b.getGradientTextureData());
}

} // namespace slughorn::test
