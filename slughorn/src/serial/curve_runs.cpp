// Curve runs (FORMAT.md, "Curve runs"). Per shape: u32 curve count, u32 run count, u32 coding,
// the u32 curve count of each run, then the points: each run's start, then control and end of
// each of its curves. Coding 0..MAX_EXPONENT: a coordinate is int16 / 2^coding; FLOAT_CODING:
// float32. The integer coding is used only when every coordinate comes back bit for bit.

#include "serial/curve_runs.hpp"

#include <algorithm>
#include <bit>
#include <cmath>

#include "serial/bytes.hpp"
#include "slughorn/detail/parallel_chunks.hpp"

namespace slughorn::serial::detail {

namespace {

constexpr uint32_t FLOAT_CODING = 0xFFFFFFFFu;
// int16 * 2^-63 is still a normal float, so decoding multiplies exactly.
constexpr int MAX_EXPONENT = 63;
// Smallest per-shape segment: its three header words; a curve takes at least two points of
// two int16.
constexpr std::size_t SEGMENT_HEADER_BYTES = 12;
constexpr std::size_t MIN_CURVE_BYTES = 8;

// A run starts wherever a curve's p1 is not bit-identical to the previous curve's p3 (-0 and
// +0 differ: the points must come back exactly).
bool continues(const Curve& previous, const Curve& next) {
	return std::bit_cast<uint32_t>(previous.x3) == std::bit_cast<uint32_t>(next.x1) &&
		std::bit_cast<uint32_t>(previous.y3) == std::bit_cast<uint32_t>(next.y1);
}

// The smallest e with v * 2^e an integer (v finite).
int fractionalBits(slug_t v) {
	const uint32_t bits = std::bit_cast<uint32_t>(v);
	const uint32_t mantissa = bits & 0x7FFFFFu;
	const uint32_t biased = (bits >> 23) & 0xFFu;

	if(biased == 0 && mantissa == 0) return 0;

	// v = significand * 2^(exponent - 150), subnormals with exponent 1 and no implicit bit.
	const uint32_t significand = biased ? mantissa | 0x800000u : mantissa;
	const int exponent = biased ? int(biased) : 1;

	return std::max(0, 150 - exponent - std::countr_zero(significand));
}

// The exponent that stores every coordinate of `curves` as an exact int16, or FLOAT_CODING.
uint32_t codingOf(const Curves& curves) {
	int exponent = 0;
	slug_t largest = 0;

	for(const Curve& c : curves)
		for(slug_t v : {c.x1, c.y1, c.x2, c.y2, c.x3, c.y3}) {
			if(std::signbit(v) && v == 0) return FLOAT_CODING;

			exponent = std::max(exponent, fractionalBits(v));
			largest = std::max(largest, std::fabs(v));
		}

	// |v| * 2^e <= 32767 for all v (the scaled values are integers, so -32768 is never needed).
	if(exponent > MAX_EXPONENT || std::ldexp(double(largest), exponent) > INT16_MAX) return FLOAT_CODING;

	return static_cast<uint32_t>(exponent);
}

// Bytes of one point in a coding.
std::size_t pointBytes(uint32_t coding) {
	return coding == FLOAT_CODING ? 2 * sizeof(slug_t) : 2 * sizeof(int16_t);
}

// A shape's segment header.
struct SegmentHeader {
	uint32_t curveCount;
	uint32_t runCount;
	uint32_t coding;
};

SegmentHeader readHeader(ByteReader& reader) {
	SegmentHeader header;

	header.curveCount = reader.read<uint32_t>("a segment header");
	header.runCount = reader.read<uint32_t>("a segment header");
	header.coding = reader.read<uint32_t>("a segment header");

	return header;
}

// Appends the points of one shape in its coding.
class PointWriter {
public:
	PointWriter(uint8_t* out, uint32_t coding): _out(out), _float(coding == FLOAT_CODING), _scale(_float ? 1 : std::ldexp(1.0, int(coding))) {}

	void put(slug_t x, slug_t y) {
		if(_float) {
			store(x);
			store(y);
		}

		else {
			store(static_cast<int16_t>(double(x) * _scale));
			store(static_cast<int16_t>(double(y) * _scale));
		}
	}

	uint8_t* end() const noexcept { return _out; }

private:
	template<typename T>
	void store(T value) {
		std::memcpy(_out, &value, sizeof(T));
		_out += sizeof(T);
	}

	uint8_t* _out;
	bool _float;
	double _scale;
};

// The curves of one shape from its points, runs sharing their start points; Point reads one
// point and returns the bytes it took.
template<typename Point>
void readRuns(const uint8_t* bytes, const std::vector<uint32_t>& runs, Curves& curves, Point point) {
	Curve* c = curves.data();

	for(uint32_t length : runs) {
		slug_t x;
		slug_t y;

		bytes += point(bytes, x, y);

		for(const Curve* end = c + length; c != end; c++) {
			c->x1 = x;
			c->y1 = y;
			bytes += point(bytes, c->x2, c->y2);
			bytes += point(bytes, c->x3, c->y3);
			x = c->x3;
			y = c->y3;
		}
	}
}

} // namespace

std::vector<uint8_t> encodeCurveRuns(const std::vector<Shape>& shapes) {
	// First the coding and runs of every shape, to size the buffer once.
	std::vector<uint32_t> codings;
	std::vector<uint32_t> runs;
	std::vector<std::size_t> runCounts;
	std::size_t total = 0;

	codings.reserve(shapes.size());
	runCounts.reserve(shapes.size());

	for(const Shape& shape : shapes) {
		const Curves& curves = shape.curves;
		const std::size_t first = runs.size();

		for(std::size_t i = 0; i < curves.size(); i++) {
			if(i == 0 || !continues(curves[i - 1], curves[i])) runs.push_back(0);

			runs.back()++;
		}

		const std::size_t runCount = runs.size() - first;
		const std::size_t points = runCount + 2 * curves.size();

		codings.push_back(codingOf(curves));
		runCounts.push_back(runCount);
		total += SEGMENT_HEADER_BYTES + 4 * runCount + points * pointBytes(codings.back());
	}

	std::vector<uint8_t> out(total);
	uint8_t* at = out.data();
	const uint32_t* run = runs.data();

	for(std::size_t s = 0; s < shapes.size(); s++) {
		const Curves& curves = shapes[s].curves;
		const uint32_t header[] = {static_cast<uint32_t>(curves.size()), static_cast<uint32_t>(runCounts[s]), codings[s]};

		std::memcpy(at, header, sizeof(header));
		at += sizeof(header);

		if(runCounts[s]) std::memcpy(at, run, 4 * runCounts[s]);

		at += 4 * runCounts[s];

		PointWriter points(at, codings[s]);
		std::size_t c = 0;

		for(const uint32_t* end = run + runCounts[s]; run != end; run++) {
			points.put(curves[c].x1, curves[c].y1);

			for(uint32_t k = 0; k < *run; k++, c++) {
				points.put(curves[c].x2, curves[c].y2);
				points.put(curves[c].x3, curves[c].y3);
			}
		}

		at = points.end();
	}

	return out;
}

std::vector<Curves> decodeCurveRuns(std::span<const uint8_t> bytes, std::size_t shapeCount, const Field& view) {
	ByteReader reader(bytes, view);

	// Each shape needs its segment header: a bound before reserving.
	if(shapeCount > bytes.size() / SEGMENT_HEADER_BYTES)
		view.fail("holds " + std::to_string(bytes.size()) + " bytes, too few for the segments of " + std::to_string(shapeCount) + " shapes");

	// First every segment's header, in order: each says how long its segment is. Then the
	// segments, chunk by chunk in parallel, from where their headers start. Among the headers,
	// and then among the segments, the first bad shape is the one named (runChunks rethrows the
	// lowest chunk's error).
	std::vector<std::size_t> starts(shapeCount);

	for(std::size_t s = 0; s < shapeCount; s++) {
		const auto fail = [&](const std::string& problem) { view.fail("shape " + std::to_string(s) + ": " + problem); };

		starts[s] = reader.offset();

		const SegmentHeader header = readHeader(reader);

		if(header.coding != FLOAT_CODING && header.coding > uint32_t(MAX_EXPONENT))
			fail("coding " + std::to_string(header.coding) + " is neither an exponent in [0, " + std::to_string(MAX_EXPONENT) + "] nor " +
				std::to_string(FLOAT_CODING) + " (float32)");
		if(header.runCount > header.curveCount || (header.curveCount > 0 && header.runCount == 0))
			fail(std::to_string(header.runCount) + " runs for " + std::to_string(header.curveCount) + " curves");
		if(header.curveCount > reader.left() / MIN_CURVE_BYTES)
			fail(std::to_string(header.curveCount) + " curves cannot fit in the " + std::to_string(reader.left()) + " bytes left");

		reader.take(std::size_t(header.runCount) * 4, "the run lengths");
		reader.take((std::size_t(header.runCount) + 2 * std::size_t(header.curveCount)) * pointBytes(header.coding), "the points");
	}

	if(reader.left() != 0)
		view.fail(std::to_string(reader.left()) + " bytes are left after the segments of the " + std::to_string(shapeCount) + " shapes");

	const auto headerAt = [&](std::size_t s) {
		ByteReader at(bytes.subspan(starts[s]), view);

		return readHeader(at);
	};
	std::vector<Curves> out(shapeCount);
	const std::vector<std::size_t> bounds = chunkBounds(shapeCount, [&](std::size_t s) { return std::size_t(headerAt(s).curveCount); }, MIN_CURVES_PER_THREAD);

	runChunks(bounds.size() - 1, [&](std::size_t c) {
		std::vector<uint32_t> runs;

		for(std::size_t s = bounds[c]; s < bounds[c + 1]; s++) {
			const auto fail = [&](const std::string& problem) { view.fail("shape " + std::to_string(s) + ": " + problem); };
			const SegmentHeader header = headerAt(s);
			const uint8_t* lengths = bytes.data() + starts[s] + SEGMENT_HEADER_BYTES;
			uint64_t total = 0;

			runs.resize(header.runCount);

			if(header.runCount) std::memcpy(runs.data(), lengths, std::size_t(header.runCount) * 4);

			for(uint32_t r = 0; r < header.runCount; r++) {
				if(runs[r] == 0) fail("run " + std::to_string(r) + " has no curves");

				total += runs[r];
			}

			if(total != header.curveCount)
				fail("the run lengths add up to " + std::to_string(total) + ", not its " + std::to_string(header.curveCount) + " curves");

			const uint8_t* points = lengths + std::size_t(header.runCount) * 4;
			Curves& curves = out[s];

			curves.resize(header.curveCount);

			if(header.coding == FLOAT_CODING) {
				readRuns(points, runs, curves, [](const uint8_t* at, slug_t& x, slug_t& y) {
					std::memcpy(&x, at, sizeof(slug_t));
					std::memcpy(&y, at + sizeof(slug_t), sizeof(slug_t));

					return 2 * sizeof(slug_t);
				});

				for(std::size_t i = 0; i < curves.size(); i++)
					if(!isFinite(curves[i])) fail("curve " + std::to_string(i) + " has a non-finite coordinate");
			}

			else {
				// int16 * 2^-coding is exact in float (MAX_EXPONENT).
				const slug_t scale = std::ldexp(1.0f, -int(header.coding));

				readRuns(points, runs, curves, [scale](const uint8_t* at, slug_t& x, slug_t& y) {
					int16_t xy[2];

					std::memcpy(xy, at, sizeof(xy));
					x = slug_t(xy[0]) * scale;
					y = slug_t(xy[1]) * scale;

					return sizeof(xy);
				});
			}
		}
	});

	return out;
}

} // namespace slughorn::serial::detail
