// Four independent 64-bit lanes over 32-byte blocks, so that the multiplies overlap: a file's
// digest costs well under the time of reading its bytes. Each step is a bijection of the lane for
// a fixed word and of the word for a fixed lane, so changing any one 8-byte word always changes
// the digest; the rotation carries high bits down into later products.

#include "serial/content_digest.hpp"

#include <bit>
#include <cstdio>
#include <cstring>

namespace slughorn::serial::detail {

namespace {

constexpr uint64_t MULTIPLIER_A = 0x9E3779B185EBCA87ull; // odd: multiplying is a bijection
constexpr uint64_t MULTIPLIER_B = 0xC2B2AE3D27D4EB4Full;
constexpr std::size_t LANES = 4;
constexpr std::size_t WORD_BYTES = sizeof(uint64_t);

uint64_t step(uint64_t lane, uint64_t word) {
	return std::rotl(lane + word * MULTIPLIER_B, 31) * MULTIPLIER_A;
}

// Little-endian words (the file's byte order, whatever the host's).
uint64_t wordAt(const uint8_t* bytes) {
	uint64_t w;

	std::memcpy(&w, bytes, sizeof(w));

	if constexpr(std::endian::native == std::endian::big) w = __builtin_bswap64(w);

	return w;
}

struct Lanes {
	uint64_t lane[LANES] = {MULTIPLIER_A, MULTIPLIER_B, ~MULTIPLIER_A, ~MULTIPLIER_B};

	// The length first (it tells a zero-padded tail from a longer view), then whole blocks through
	// lanes 0 to 3 (locals, so that the four products overlap), then the words left, from lane 0.
	void add(std::span<const uint8_t> bytes) {
		const uint8_t* at = bytes.data();
		std::size_t left = bytes.size();
		uint64_t l0 = step(lane[0], uint64_t(left));
		uint64_t l1 = lane[1];
		uint64_t l2 = lane[2];
		uint64_t l3 = lane[3];

		for(; left >= LANES * WORD_BYTES; at += LANES * WORD_BYTES, left -= LANES * WORD_BYTES) {
			l0 = step(l0, wordAt(at));
			l1 = step(l1, wordAt(at + WORD_BYTES));
			l2 = step(l2, wordAt(at + 2 * WORD_BYTES));
			l3 = step(l3, wordAt(at + 3 * WORD_BYTES));
		}

		lane[0] = l0;
		lane[1] = l1;
		lane[2] = l2;
		lane[3] = l3;

		for(std::size_t i = 0; left > 0; i++) {
			uint8_t word[WORD_BYTES] = {};
			const std::size_t n = left < WORD_BYTES ? left : WORD_BYTES;

			std::memcpy(word, at, n);
			lane[i] = step(lane[i], wordAt(word));
			at += n;
			left -= n;
		}
	}

	uint64_t finish() const {
		uint64_t h = 0;

		for(uint64_t l : lane) h = step(h ^ step(0, l), 0) + MULTIPLIER_B;

		return h ^ (h >> 29);
	}
};

} // namespace

uint64_t contentDigest(uint32_t width, const std::vector<std::span<const uint8_t>>& views) {
	Lanes lanes;

	lanes.lane[0] = step(lanes.lane[0], width);
	lanes.lane[1] = step(lanes.lane[1], uint64_t(views.size()));

	for(const std::span<const uint8_t> view : views) lanes.add(view);

	return lanes.finish();
}

std::string digestText(uint64_t digest) {
	char text[17];

	std::snprintf(text, sizeof(text), "%016llx", static_cast<unsigned long long>(digest));

	return text;
}

} // namespace slughorn::serial::detail
