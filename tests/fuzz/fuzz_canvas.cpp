// libFuzzer harness for Canvas and Path numeric input (coordinates from users, data files and
// animations): the bytes are a program of path, transform, style and paint operations whose
// numbers are either raw float32 bits (NaN, infinities, subnormals, 1e38 all reachable) or picked
// from a table of edge values, then build() and a decode of every shape. Aborts on an error with
// no message or a built atlas with a shape decode() refuses. Build and run: ./build.sh fuzz [seconds].

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <tuple>

#include <slughorn/canvas.hpp>
#include <slughorn/composite_render.hpp>
#include <slughorn/render.hpp>

namespace {

using slughorn::slug_t;

constexpr std::array<slug_t, 16> EDGE_VALUES = {0.0f, -0.0f, 1.0f, -1.0f, 0.5f, 1e-30f, 1e-7f, 1e7f, 1e38f, -1e38f,
	std::numeric_limits<slug_t>::infinity(), -std::numeric_limits<slug_t>::infinity(), std::numeric_limits<slug_t>::quiet_NaN(),
	std::numeric_limits<slug_t>::denorm_min(), 3.14159265f, 1000.0f};
// Paint operations per input: a bound on the work one input can ask for.
constexpr int MAX_PAINTS = 8;

// The input as a stream of operands; past its end, zeros.
struct Program {
	const uint8_t* data;
	std::size_t size;
	std::size_t at = 0;

	uint8_t byte() { return at < size ? data[at++] : 0; }

	// A number: a tag byte picks a small integer, an edge value or raw float bits.
	slug_t number() {
		const uint8_t tag = byte();

		if(tag < 128) return slug_t(tag) / 16 - 2;
		if(tag < 192) return EDGE_VALUES[tag % EDGE_VALUES.size()];

		uint32_t bits = 0;

		for(int i = 0; i < 4; i++) bits |= uint32_t(byte()) << (8 * i);

		slug_t value;

		std::memcpy(&value, &bits, sizeof(value));

		return value;
	}

	// N numbers in input order. An operation's operands are read through this, never as several
	// number() calls in one argument list: the order of those is unspecified (GCC reads the last
	// first, clang the first), and a seed must be the same program under every compiler.
	template <std::size_t N>
	std::array<slug_t, N> numbers() {
		std::array<slug_t, N> values;

		for(slug_t& value : values) value = number();

		return values;
	}

	// `operation` called with N numbers read in input order (numbers()).
	template <std::size_t N, class Operation>
	void with(Operation operation) {
		std::apply(operation, numbers<N>());
	}

	bool done() const { return at >= size; }
};

void run(Program& p) {
	slughorn::Atlas atlas;
	slughorn::canvas::Canvas canvas(atlas);
	int paints = 0;

	canvas.beginComposite();

	while(!p.done() && paints < MAX_PAINTS) {
		switch(p.byte() % 24) {
		case 0: p.with<2>([&](auto... v) { canvas.moveTo(v...); }); break;
		case 1: p.with<2>([&](auto... v) { canvas.lineTo(v...); }); break;
		case 2: p.with<4>([&](auto... v) { canvas.quadTo(v...); }); break;
		case 3: p.with<6>([&](auto... v) { canvas.bezierTo(v...); }); break;
		case 4: canvas.closePath(); break;
		case 5: p.with<4>([&](auto... v) { canvas.rect(v...); }); break;
		case 6: p.with<5>([&](auto... v) { canvas.roundedRect(v...); }); break;
		case 7: p.with<3>([&](auto... v) { canvas.circle(v...); }); break;
		case 8: p.with<4>([&](auto... v) { canvas.ellipse(v...); }); break;
		case 9: {
			const auto [x, y, r, from, to] = p.numbers<5>();

			canvas.arc(x, y, r, from, to, p.byte() % 2 != 0);
			break;
		}
		case 10: p.with<5>([&](auto... v) { canvas.arcTo(v...); }); break;
		case 11: canvas.save(); break;
		case 12: canvas.restore(); break;
		case 13: p.with<2>([&](auto... v) { canvas.translate(v...); }); break;
		case 14: canvas.rotate(p.number()); break;
		case 15: p.with<2>([&](auto... v) { canvas.scale(v...); }); break;
		case 16: canvas.setLineCap(slughorn::canvas::LineCap(p.byte() % 3)).setLineJoin(slughorn::canvas::LineJoin(p.byte() % 3)); break;
		case 17: canvas.setMiterLimit(p.number()); break;
		case 18: canvas.setFillRule(p.byte() % 2 ? slughorn::FillRule::EvenOdd : slughorn::FillRule::NonZero); break;
		case 19: paints++; canvas.fill(slughorn::Color{1, 0, 0, 1}, p.number()); break;
		case 20: paints++; canvas.stroke(p.number(), slughorn::Color{0, 0, 1, 1}); break;
		case 21: {
			paints++;

			const auto [x0, y0, x1, y1, stop0, stop1] = p.numbers<6>();
			const slughorn::canvas::GradientHandle gradient = canvas.createLinearGradient(x0, y0, x1, y1, {{stop0, {1, 1, 0, 1}}, {stop1, {0, 1, 1, 1}}});

			canvas.fillGradient(gradient);
			break;
		}
		case 22: {
			paints++;

			const auto spread = slughorn::GradientInfo::Spread(p.byte() % 3);
			const auto [x0, y0, r0, x1, y1, r1, stop0, stop1] = p.numbers<8>();
			const slughorn::canvas::GradientHandle gradient = canvas.createRadialGradient(x0, y0, r0, x1, y1, r1,
				{{stop0, {1, 0, 1, 1}}, {stop1, {0, 1, 0, 0.5f}}}, spread);

			canvas.fillGradient(gradient);
			break;
		}
		case 23: {
			paints++;

			const auto spread = slughorn::GradientInfo::Spread(p.byte() % 3);
			const auto [x, y, from, to, stop0, stop1] = p.numbers<6>();
			const slughorn::canvas::GradientHandle gradient = canvas.createSweepGradient(x, y, from, to, {{stop0, {1, 0, 0, 1}}, {stop1, {0, 0, 1, 1}}}, spread);

			canvas.strokeGradient(p.number(), gradient);
			break;
		}
		}
	}

	canvas.finalize("fuzz");
	atlas.build();

	if(!atlas.is_built()) std::abort();

	for(const slughorn::Shape& shape : atlas.shapes()) slughorn::render::decode(atlas, shape.key);

	// Every gradient sampled where the program's numbers put it (NaN, infinities and 1e38
	// included): spreads and two-circle roots of any input.
	for(uint32_t id = 1; id <= atlas.gradients().size(); id++)
		for(int i = 0; i < 4 && !p.done(); i++) {
			const auto [x, y] = p.numbers<2>();

			slughorn::render::sampleGradient(atlas, id, x, y);
		}
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
	Program program{data, size};

	try {
		run(program);
	} catch(const std::exception& error) {
		if(error.what()[0] == '\0') std::abort();
	}

	return 0;
}
