// Stroke expansion and arc-length sampling of the Canvas API: time per strokePath() and the
// curves it produces (width relative to the shape from hairline to heavy), time to build the
// length table and per sample(t). Prints numbers; never a pass/fail test.
//
//   ./build.sh bench canvas_stroke
//
// Counters: curves (fill curves of the stroked outline; the same at every scale).

#include <benchmark/benchmark.h>

#include <slughorn/canvas.hpp>

using namespace slughorn::literals;
using slughorn::canvas::LineCap;
using slughorn::canvas::LineJoin;
using slughorn::canvas::Path;

namespace {

enum class Shape { Circle, RoundedRect, QuadraticS, CubicS, Zigzag };

Path centerline(Shape shape) {
	Path p;

	switch(shape) {
	case Shape::Circle: p.circle(0.5_cv, 0.5_cv, 0.4_cv); break;
	case Shape::RoundedRect: p.roundedRect(0.1_cv, 0.1_cv, 0.8_cv, 0.8_cv, 0.15_cv); break;
	case Shape::QuadraticS:
		p.moveTo(0.1_cv, 0.5_cv).quadTo(0.25_cv, 0.05_cv, 0.5_cv, 0.5_cv).quadTo(0.75_cv, 0.95_cv, 0.9_cv, 0.5_cv);
		break;
	case Shape::CubicS: p.moveTo(0, 0).bezierTo(0.3_cv, 0.6_cv, 0.7_cv, -0.6_cv, 1, 0); break;
	case Shape::Zigzag:
		p.moveTo(0, 0);
		for(int i = 1; i <= 16; i++) p.lineTo(slughorn::cv(i) / 16_cv, (i % 2) ? 0.3_cv : 0_cv);
		break;
	}

	return p.setLineCap(LineCap::Round).setLineJoin(LineJoin::Round);
}

// state.range(0): the width in thousandths of the shape's size.
void strokePath(benchmark::State& state, Shape shape) {
	const Path base = centerline(shape);
	const slughorn::slug_t width = slughorn::cv(state.range(0)) / 1000_cv;
	std::size_t curves = 0;

	for(auto _ : state) {
		Path p = base;

		p.strokePath(width);
		benchmark::DoNotOptimize(p.subPaths().data());
		state.PauseTiming();
		curves = p.toCurves().size();
		state.ResumeTiming();
	}

	state.counters["curves"] = static_cast<double>(curves);
}

void sampleTable(benchmark::State& state) {
	for(auto _ : state) {
		Path p = centerline(Shape::CubicS);

		benchmark::DoNotOptimize(p.arcLength());
	}
}

void samplePoint(benchmark::State& state) {
	const Path p = centerline(Shape::CubicS);
	double t = 0;

	p.arcLength();

	for(auto _ : state) {
		benchmark::DoNotOptimize(p.sample(t));
		t = t > 1 ? 0 : t + 0.013;
	}
}

} // namespace

BENCHMARK_CAPTURE(strokePath, circle, Shape::Circle)->Arg(1)->Arg(60)->Arg(300);
BENCHMARK_CAPTURE(strokePath, rounded_rect, Shape::RoundedRect)->Arg(1)->Arg(60)->Arg(300);
BENCHMARK_CAPTURE(strokePath, quadratic_s, Shape::QuadraticS)->Arg(1)->Arg(60)->Arg(300);
BENCHMARK_CAPTURE(strokePath, cubic_s, Shape::CubicS)->Arg(1)->Arg(60)->Arg(300);
BENCHMARK_CAPTURE(strokePath, zigzag, Shape::Zigzag)->Arg(1)->Arg(60)->Arg(300);
BENCHMARK(sampleTable);
BENCHMARK(samplePoint);
