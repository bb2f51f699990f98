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

	bool done() const { return at >= size; }
};

void run(Program& p) {
	slughorn::Atlas atlas;
	slughorn::canvas::Canvas canvas(atlas);
	int paints = 0;

	canvas.beginComposite();

	while(!p.done() && paints < MAX_PAINTS) {
		switch(p.byte() % 24) {
		case 0: canvas.moveTo(p.number(), p.number()); break;
		case 1: canvas.lineTo(p.number(), p.number()); break;
		case 2: canvas.quadTo(p.number(), p.number(), p.number(), p.number()); break;
		case 3: canvas.bezierTo(p.number(), p.number(), p.number(), p.number(), p.number(), p.number()); break;
		case 4: canvas.closePath(); break;
		case 5: canvas.rect(p.number(), p.number(), p.number(), p.number()); break;
		case 6: canvas.roundedRect(p.number(), p.number(), p.number(), p.number(), p.number()); break;
		case 7: canvas.circle(p.number(), p.number(), p.number()); break;
		case 8: canvas.ellipse(p.number(), p.number(), p.number(), p.number()); break;
		case 9: canvas.arc(p.number(), p.number(), p.number(), p.number(), p.number(), p.byte() % 2 != 0); break;
		case 10: canvas.arcTo(p.number(), p.number(), p.number(), p.number(), p.number()); break;
		case 11: canvas.save(); break;
		case 12: canvas.restore(); break;
		case 13: canvas.translate(p.number(), p.number()); break;
		case 14: canvas.rotate(p.number()); break;
		case 15: canvas.scale(p.number(), p.number()); break;
		case 16: canvas.setLineCap(slughorn::canvas::LineCap(p.byte() % 3)).setLineJoin(slughorn::canvas::LineJoin(p.byte() % 3)); break;
		case 17: canvas.setMiterLimit(p.number()); break;
		case 18: canvas.setFillRule(p.byte() % 2 ? slughorn::FillRule::EvenOdd : slughorn::FillRule::NonZero); break;
		case 19: paints++; canvas.fill(slughorn::Color{1, 0, 0, 1}, p.number()); break;
		case 20: paints++; canvas.stroke(p.number(), slughorn::Color{0, 0, 1, 1}); break;
		case 21: {
			paints++;

			const slughorn::canvas::GradientHandle gradient = canvas.createLinearGradient(p.number(), p.number(), p.number(), p.number(),
				{{p.number(), {1, 1, 0, 1}}, {p.number(), {0, 1, 1, 1}}});

			canvas.fillGradient(gradient);
			break;
		}
		case 22: {
			paints++;

			const auto spread = slughorn::GradientInfo::Spread(p.byte() % 3);
			const slughorn::canvas::GradientHandle gradient = canvas.createRadialGradient(p.number(), p.number(), p.number(), p.number(), p.number(),
				p.number(), {{p.number(), {1, 0, 1, 1}}, {p.number(), {0, 1, 0, 0.5f}}}, spread);

			canvas.fillGradient(gradient);
			break;
		}
		case 23: {
			paints++;

			const auto spread = slughorn::GradientInfo::Spread(p.byte() % 3);
			const slughorn::canvas::GradientHandle gradient = canvas.createSweepGradient(p.number(), p.number(), p.number(), p.number(),
				{{p.number(), {1, 0, 0, 1}}, {p.number(), {0, 0, 1, 1}}}, spread);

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
		for(int i = 0; i < 4 && !p.done(); i++) slughorn::render::sampleGradient(atlas, id, p.number(), p.number());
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
