#include "slughorn/ray_walk.hpp"

#include <algorithm>
#include <bit>
#include <cstring>
#include <vector>

#include "slughorn/detail/texture_layout.hpp"

namespace slughorn {

namespace {

// A point as its two coordinates' bits: the root code reads sign bits, so -0 and +0 differ.
uint64_t pointBits(slug_t x, slug_t y) {
	return uint64_t(std::bit_cast<uint32_t>(x)) << 32 | std::bit_cast<uint32_t>(y);
}

// Where walking forward from s (past the curves reaching at least s) and backwards (past those
// whose reach less the span is at most s) pass as many of `reaches` (one axis' list curves):
// splitting there balances the two walks over the shape, each list's share of them alike. Where
// they tie over a range (a square's two sides), its middle.
slug_t balancedSplit(std::vector<slug_t>& reaches, slug_t span, slug_t low, slug_t high) {
	std::sort(reaches.begin(), reaches.end());

	// The balance, backward minus forward, grows with s.
	const auto balance = [&](slug_t s) {
		return (std::upper_bound(reaches.begin(), reaches.end(), s + span) - reaches.begin()) -
			(reaches.end() - std::lower_bound(reaches.begin(), reaches.end(), s));
	};
	// The first s in [low, high] where balance(s) reaches `atLeast` (bisection).
	const auto first = [&](std::ptrdiff_t atLeast) {
		slug_t a = low;
		slug_t b = high;

		for(int i = 0; i < 32; i++) {
			const slug_t s = a + (b - a) * 0.5f;

			if(balance(s) < atLeast) a = s;
			else b = s;
		}

		return a + (b - a) * 0.5f;
	};

	return first(0) + (first(1) - first(0)) * 0.5f;
}

} // namespace

RayWalk rayWalk(const Curve* localCurves, std::size_t count) {
	RayWalk walk;

	if(count == 0) return walk;

	// Every crossing of a line cancels against another exactly when each curve's start is some
	// curve's end, bit for bit (the root code then counts a shared endpoint once either way).
	std::vector<uint64_t> starts(count);
	std::vector<uint64_t> ends(count);
	slug_t lowX = localCurves[0].x1;
	slug_t highX = lowX;
	slug_t lowY = localCurves[0].y1;
	slug_t highY = lowY;
	std::vector<slug_t> reachX;
	std::vector<slug_t> reachY;

	for(std::size_t i = 0; i < count; i++) {
		const Curve& c = localCurves[i];
		const slug_t minX = std::min({c.x1, c.x2, c.x3});
		const slug_t maxX = std::max({c.x1, c.x2, c.x3});
		const slug_t minY = std::min({c.y1, c.y2, c.y3});
		const slug_t maxY = std::max({c.y1, c.y2, c.y3});

		starts[i] = pointBits(c.x1, c.y1);
		ends[i] = pointBits(c.x3, c.y3);
		lowX = std::min(lowX, minX);
		highX = std::max(highX, maxX);
		lowY = std::min(lowY, minY);
		highY = std::max(highY, maxY);

		// A line along an axis is in no list of that axis (FORMAT.md): its span does not count.
		if(minY != maxY) {
			walk.spanX = std::max(walk.spanX, maxX - minX);
			reachX.push_back(maxX);
		}

		if(minX != maxX) {
			walk.spanY = std::max(walk.spanY, maxY - minY);
			reachY.push_back(maxY);
		}
	}

	std::sort(starts.begin(), starts.end());
	std::sort(ends.begin(), ends.end());

	if(starts == ends) {
		walk.splitX = balancedSplit(reachX, walk.spanX, lowX, highX);
		walk.splitY = balancedSplit(reachY, walk.spanY, lowY, highY);
	}

	return walk;
}

RayWalk rayWalk(const Shape& shape, const Atlas::TextureData& curveTexture, const Atlas::TextureData& bandTexture) {
	if(shape.empty()) return {};

	const std::size_t block = std::size_t(shape.bandTexY) * bandTexture.width + shape.bandTexX;
	const std::size_t curveBase = std::size_t(shape.curveTexY) * curveTexture.width + shape.curveTexX;
	const auto channel = [&](std::size_t texel, uint32_t c) {
		const std::size_t at = (texel * layout::CHANNELS + c) * 2;

		return uint32_t(bandTexture.bytes[at]) | uint32_t(bandTexture.bytes[at + 1]) << 8;
	};
	const auto blockChannel = [&](uint32_t texel, uint32_t c) { return channel(block + texel, c); };
	const uint32_t headers = layout::bandCount(shape.bandIndirectY, shape.bandMaxY, 0, blockChannel) +
		layout::bandCount(shape.bandIndirectX, shape.bandMaxX, layout::tableXStart(shape.bandIndirectY), blockChannel);
	const std::size_t headerBase = block + layout::headerStart(shape.bandIndirectX, shape.bandIndirectY);
	std::vector<uint32_t> refs;

	for(uint32_t h = 0; h < headers; h++) {
		const std::size_t texel = headerBase + h / layout::HEADERS_PER_TEXEL;
		const uint32_t first = h % layout::HEADERS_PER_TEXEL * 2;
		const uint32_t listCount = channel(texel, first);
		const std::size_t list = block + channel(texel, first + 1);

		for(uint32_t i = 0; i < listCount; i++) refs.push_back(channel(list + i / layout::REFS_PER_TEXEL, i % layout::REFS_PER_TEXEL));
	}

	std::sort(refs.begin(), refs.end());
	refs.erase(std::unique(refs.begin(), refs.end()), refs.end());

	// A reference names the texel of (p1, p2); p3 is the next texel's first two channels.
	std::vector<Curve> curves(refs.size());

	for(std::size_t i = 0; i < refs.size(); i++) {
		float t[6];

		std::memcpy(t, curveTexture.bytes.data() + (curveBase + refs[i]) * 16, sizeof t);
		curves[i] = Curve{t[0], t[1], t[2], t[3], t[4], t[5]};
	}

	return rayWalk(curves.data(), curves.size());
}

} // namespace slughorn
