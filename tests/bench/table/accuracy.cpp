// Run time against error: every renderer / configuration is a point (time per pixel, error
// against exact coverage) per size, over DejaVu Sans printable ASCII and a set of stroked
// Canvas-like shapes, all on the same pixel grids. Prints the table, writes it as CSV and draws
// error against time (log scales) as a PNG with Cairo. Not a test.
//
//   slughorn_bench_accuracy [--out DIR] [--sizes 8,16,...] [--frames N]
//
// Renderers: the CPU renderer banded (automatic, uniform, adaptive and cost-based splits),
// evaluating all curves, and in the exact-area mode (render::Quality::Exact); FreeType's
// anti-aliased rasterizer (FT_Outline_Render on the unhinted outline slughorn loaded with
// FT_LOAD_NO_HINTING, in 26.6 on the same grid); Cairo's rasterizer (default and best
// antialiasing); with osgSlug, the GPU shader on this machine's GL (llvmpipe here) through both
// drawables with text mode off and on and in the exact-area mode, and osgText (texture
// glyphs at a font resolution of 1x and 1/8 of the pixel size, that is 8x magnified), whose
// layout differs from ours, so its error is taken after aligning each glyph by its ink
// centroid and ink area. CPU times: best of 3 runs, one thread; GPU: ns/pixel from each page's
// median frame less that of an empty page (clear and read-back) measured just before it, so
// that a change of the machine's load during the run does not land on one row, over the pixels
// of the glyph cells, and ms/frame as measured (all pages of the set). A GPU draw time smaller
// than twice its standard error (from the frames' spread) is measured again with more frames,
// up to 8 times as many, and printed as "not resolved" if it stays below: it is then left out of
// the CSV's time column and of the plot.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <cairo.h>
#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_OUTLINE_H

#include <slughorn/exact_coverage.hpp>
#include <slughorn/freetype.hpp>
#include <slughorn/render.hpp>

#include "../../slughorn/coverage_check.hpp"
#include "../../slughorn/test_shapes.hpp"
#include "../measure/machine.hpp"
#include "../measure/timings.hpp"

#if SLUGHORN_BENCH_GL
#include <osg/Geode>
#include <osgSlug/Atlas.hpp>
#include <osgSlug/GL3ShapeDrawable.hpp>
#include <osgSlug/HeadlessRenderer.hpp>
#include <osgSlug/SSBOShapeDrawable.hpp>
#include <osgText/Text>
#endif

namespace {

using namespace slughorn;
using Clock = std::chrono::steady_clock;

// Pixels of margin around each shape's box, and the fractional grid offset.
constexpr double MARGIN = 2;
constexpr double SHIFT_X = 0.37;
constexpr double SHIFT_Y = 0.21;

// The smallest mean error the plot's log axis shows (the CPU's exact area is about 3e-8).
constexpr double MIN_PLOTTED_ERROR = 1e-9;

// How many times the requested frames a GPU page may take to resolve its draw time.
constexpr int MAX_FRAME_FACTOR = 8;

// One shape of a set, on its grid at one size.
struct Item {
	Key key;
	Curves curves; // em-space
	FillRule rule = FillRule::NonZero;
	GridFrame frame;
	std::vector<double> exact;
};

struct Set {
	std::string name;
	std::vector<Item> items;
	std::size_t pixels = 0;
};

// A point of the plot.
struct Point {
	std::string set;
	std::string renderer;
	double pixelsPerEm = 0;
	double nsPerPixel = 0;
	double msPerFrame = 0; // GPU and osgText only
	test::ErrorStats error;
	bool timeResolved = true; // false: the GPU draw time was lost in the frame-time noise
};

GridFrame frameFor(const Curves& curves, double ppem) {
	const CurveExtent e = exactExtent(curves);
	const auto w = uint32_t(std::ceil((e.maxX - e.minX) * ppem + 2 * MARGIN + 1));
	const auto h = uint32_t(std::ceil((e.maxY - e.minY) * ppem + 2 * MARGIN + 1));

	return {e.minX - (MARGIN + SHIFT_X) / ppem, e.maxY + (MARGIN + SHIFT_Y) / ppem, ppem, w, h};
}

Set makeSet(const std::string& name, const std::vector<std::pair<Key, Curves>>& shapes, double ppem) {
	Set set{name, {}, 0};

	for(const auto& [key, curves] : shapes) {
		Item item{key, curves, FillRule::NonZero, frameFor(curves, ppem), {}};

		item.exact = exact::coverage(item.curves, item.frame, item.rule);
		set.pixels += item.exact.size();
		set.items.push_back(std::move(item));
	}

	return set;
}

// Times `run` (which renders the whole set into grids): the best of 3 runs.
double bestSeconds(const std::function<void()>& run) {
	double best = 1e30;

	for(int i = 0; i < 3; i++) {
		const auto start = Clock::now();

		run();
		best = std::min(best, std::chrono::duration<double>(Clock::now() - start).count());
	}

	return best;
}

test::ErrorStats errorOf(const Set& set, const std::vector<render::Grid>& grids) {
	test::ErrorStats total;

	for(std::size_t i = 0; i < set.items.size(); i++) test::accumulate(total, test::compare(grids[i], set.items[i].exact));

	return total;
}

render::Grid emptyGrid(const GridFrame& f) {
	render::Grid g;

	g.width = f.width;
	g.height = f.height;
	g.pixels.assign(std::size_t(f.width) * f.height, 0);

	return g;
}

// ---- CPU renderer --------------------------------------------------------------------------

using Placement = std::function<std::pair<std::vector<slug_t>, std::vector<slug_t>>(const Curves&)>;

Point cpuPoint(const Set& set, const std::string& name, const Placement& place, bool banded, render::Quality quality = render::Quality::Rays) {
	Atlas atlas(1024);

	for(const Item& item : set.items) {
		Atlas::ShapeInfo info;

		info.curves = item.curves;
		info.autoMetrics = false;
		info.fillRule = item.rule;

		if(place) std::tie(info.splitsX, info.splitsY) = place(item.curves);

		atlas.addShape(item.key, info);
	}

	atlas.build();

	std::vector<render::Sampler> samplers;

	for(const Item& item : set.items) samplers.push_back(render::decode(atlas, item.key));

	std::vector<render::Grid> grids(set.items.size());
	const double seconds = bestSeconds([&] {
		for(std::size_t i = 0; i < set.items.size(); i++) grids[i] = samplers[i].renderFrame(set.items[i].frame, banded, quality);
	});

	return {set.name, name, set.items[0].frame.pixelsPerEm, seconds * 1e9 / double(set.pixels), 0, errorOf(set, grids)};
}

// ---- FreeType ------------------------------------------------------------------------------

// The curves as a FreeType outline in 26.6 pixels of `frame` (y up from the bitmap's bottom):
// each quadratic is a conic, exactly.
struct FreeTypeOutline {
	std::vector<FT_Vector> points;
	std::vector<char> tags;
	std::vector<short> contours;

	FreeTypeOutline(const Curves& curves, const GridFrame& f) {
		const auto at = [&](slug_t x, slug_t y) {
			return FT_Vector{FT_Pos(std::lround((double(x) - f.left) * f.pixelsPerEm * 64)),
				FT_Pos(std::lround((double(y) - (f.top - f.height / f.pixelsPerEm)) * f.pixelsPerEm * 64))};
		};

		for(const Curves& contour : splitContours(curves)) {
			points.push_back(at(contour.front().x1, contour.front().y1));
			tags.push_back(FT_CURVE_TAG_ON);

			for(std::size_t i = 0; i < contour.size(); i++) {
				points.push_back(at(contour[i].x2, contour[i].y2));
				tags.push_back(FT_CURVE_TAG_CONIC);

				// The closing point is the contour's first.
				if(i + 1 < contour.size()) {
					points.push_back(at(contour[i].x3, contour[i].y3));
					tags.push_back(FT_CURVE_TAG_ON);
				}
			}

			contours.push_back(short(points.size() - 1));
		}
	}

	FT_Outline outline() {
		FT_Outline o{};

		o.n_points = short(points.size());
		o.n_contours = short(contours.size());
		o.points = points.data();
		o.tags = tags.data();
		o.contours = contours.data();
		o.flags = FT_OUTLINE_NONE;

		return o;
	}
};

Point freetypePoint(const Set& set) {
	FT_Library library = nullptr;

	FT_Init_FreeType(&library);

	std::vector<FreeTypeOutline> outlines;

	for(const Item& item : set.items) outlines.emplace_back(item.curves, item.frame);

	std::vector<std::vector<unsigned char>> bitmaps(set.items.size());
	const double seconds = bestSeconds([&] {
		for(std::size_t i = 0; i < set.items.size(); i++) {
			const GridFrame& f = set.items[i].frame;

			bitmaps[i].assign(std::size_t(f.width) * f.height, 0);

			FT_Bitmap target{};

			target.rows = f.height;
			target.width = f.width;
			target.pitch = int(f.width);
			target.buffer = bitmaps[i].data();
			target.num_grays = 256;
			target.pixel_mode = FT_PIXEL_MODE_GRAY;

			FT_Outline o = outlines[i].outline();

			FT_Outline_Get_Bitmap(library, &o, &target);
		}
	});

	std::vector<render::Grid> grids;

	for(std::size_t i = 0; i < set.items.size(); i++) {
		render::Grid g = emptyGrid(set.items[i].frame);

		for(std::size_t p = 0; p < g.pixels.size(); p++) g.pixels[p] = slug_t(bitmaps[i][p]) / 255;

		grids.push_back(std::move(g));
	}

	FT_Done_FreeType(library);

	return {set.name, "FreeType AA", set.items[0].frame.pixelsPerEm, seconds * 1e9 / double(set.pixels), 0, errorOf(set, grids)};
}

// ---- Cairo ---------------------------------------------------------------------------------

void cairoPath(cairo_t* cr, const Curves& curves, const GridFrame& f) {
	const auto px = [&](slug_t x) { return (double(x) - f.left) * f.pixelsPerEm; };
	const auto py = [&](slug_t y) { return (f.top - double(y)) * f.pixelsPerEm; };

	for(const Curves& contour : splitContours(curves)) {
		cairo_move_to(cr, px(contour.front().x1), py(contour.front().y1));

		// A quadratic as the cubic with the same curve.
		for(const Curve& c : contour) {
			cairo_curve_to(cr, px(c.x1) + 2.0 / 3 * (px(c.x2) - px(c.x1)), py(c.y1) + 2.0 / 3 * (py(c.y2) - py(c.y1)),
				px(c.x3) + 2.0 / 3 * (px(c.x2) - px(c.x3)), py(c.y3) + 2.0 / 3 * (py(c.y2) - py(c.y3)), px(c.x3), py(c.y3));
		}

		cairo_close_path(cr);
	}
}

Point cairoPoint(const Set& set, cairo_antialias_t antialias, const std::string& name) {
	std::vector<cairo_surface_t*> surfaces;

	for(const Item& item : set.items) surfaces.push_back(cairo_image_surface_create(CAIRO_FORMAT_A8, int(item.frame.width), int(item.frame.height)));

	const double seconds = bestSeconds([&] {
		for(std::size_t i = 0; i < set.items.size(); i++) {
			cairo_t* cr = cairo_create(surfaces[i]);

			cairo_set_operator(cr, CAIRO_OPERATOR_SOURCE);
			cairo_set_source_rgba(cr, 0, 0, 0, 0);
			cairo_paint(cr);
			cairo_set_operator(cr, CAIRO_OPERATOR_OVER);
			cairo_set_source_rgba(cr, 0, 0, 0, 1);
			cairo_set_antialias(cr, antialias);
			cairo_set_fill_rule(cr, set.items[i].rule == FillRule::EvenOdd ? CAIRO_FILL_RULE_EVEN_ODD : CAIRO_FILL_RULE_WINDING);
			cairoPath(cr, set.items[i].curves, set.items[i].frame);
			cairo_fill(cr);
			cairo_destroy(cr);
		}
	});

	std::vector<render::Grid> grids;

	for(std::size_t i = 0; i < set.items.size(); i++) {
		render::Grid g = emptyGrid(set.items[i].frame);

		cairo_surface_flush(surfaces[i]);

		const unsigned char* data = cairo_image_surface_get_data(surfaces[i]);
		const int stride = cairo_image_surface_get_stride(surfaces[i]);

		for(uint32_t row = 0; row < g.height; row++) {
			for(uint32_t col = 0; col < g.width; col++) g.at(row, col) = slug_t(data[std::size_t(row) * std::size_t(stride) + col]) / 255;
		}

		grids.push_back(std::move(g));
		cairo_surface_destroy(surfaces[i]);
	}

	return {set.name, name, set.items[0].frame.pixelsPerEm, seconds * 1e9 / double(set.pixels), 0, errorOf(set, grids)};
}

#if SLUGHORN_BENCH_GL
// ---- GPU: pages of cells, one cell per item --------------------------------------------------

// The items' grids packed on pages of PAGE x PAGE pixels (shelves, row 0 at the top), all drawn
// by one renderer: one GL context for the whole run.
constexpr int PAGE = 2048;

struct Cell {
	std::size_t page = 0;
	int x = 0;
	int y = 0; // row from the top
};

std::vector<Cell> layout(const Set& set) {
	std::vector<Cell> cells;
	Cell at;
	int shelf = 0;

	for(const Item& item : set.items) {
		const int w = int(item.frame.width);
		const int h = int(item.frame.height);

		if(at.x + w > PAGE) {
			at.x = 0;
			at.y += shelf;
			shelf = 0;
		}

		if(at.y + h > PAGE) {
			at = {at.page + 1, 0, 0};
			shelf = 0;
		}

		cells.push_back(at);
		at.x += w;
		shelf = std::max(shelf, h);
	}

	return cells;
}

// Where em-space (0, 0) of an item goes on its page (pixels, y up).
osg::Vec2d originOnPage(const Cell& cell, const Item& item) {
	const GridFrame& f = item.frame;

	return {cell.x - f.left * f.pixelsPerEm, (PAGE - cell.y) - f.top * f.pixelsPerEm};
}

render::Grid cellOf(const osg::Image& image, const Item& item, const Cell& cell) {
	render::Grid g = emptyGrid(item.frame);

	for(uint32_t row = 0; row < g.height; row++) {
		for(uint32_t col = 0; col < g.width; col++) g.at(row, col) = slug_t(image.data(cell.x + int(col), PAGE - 1 - (cell.y + int(row)))[3]) / 255;
	}

	return g;
}

// Frame times of `scene` (ms, each ending with the read-back), after 2 warm-up frames.
bench::Timings frameTimes(osgSlug::HeadlessRenderer& renderer, osg::Node* scene, int frames, osg::ref_ptr<osg::Image>& last) {
	renderer.setSceneData(scene);
	renderer.render(2);

	const bench::Timings times = bench::timeMs(frames, [&] { last = renderer.render(1); });

	renderer.setSceneData(nullptr);

	return times;
}

// The summed median frame times of the pages: as measured, and less an empty page's (clear and
// read-back, measured beside each) with its error.
struct PageTimes {
	double ms = 0;
	bench::Difference drawMs;
};

// Draws each page of the set's cells (`pageScene` builds the scene of the items on one page):
// the times, and every item's grid.
PageTimes renderPages(const Set& set, const std::vector<Cell>& cells, osgSlug::HeadlessRenderer& renderer, int frames, osg::Node* emptyScene,
	const std::function<osg::ref_ptr<osg::Node>(const std::vector<std::size_t>&)>& pageScene, std::vector<render::Grid>& grids) {
	PageTimes times;

	grids.assign(set.items.size(), {});

	for(std::size_t page = 0; page <= cells.back().page; page++) {
		std::vector<std::size_t> items;

		for(std::size_t i = 0; i < cells.size(); i++) {
			if(cells[i].page == page) items.push_back(i);
		}

		osg::ref_ptr<osg::Image> image;
		osg::ref_ptr<osg::Image> emptyImage;
		const osg::ref_ptr<osg::Node> scene = pageScene(items);
		bench::Timings emptyMs = frameTimes(renderer, emptyScene, frames, emptyImage);
		bench::Timings frameMs = frameTimes(renderer, scene.get(), frames, image);

		// Too close to the empty page for the frames taken: take as many again of both, while allowed.
		for(int taken = frames; !bench::medianDifference(frameMs, emptyMs).resolved() && frameMs.count() >= bench::Timings::MIN_SAMPLES_FOR_SPREAD &&
			taken * 2 <= frames * MAX_FRAME_FACTOR; taken *= 2) {
			emptyMs.add(frameTimes(renderer, emptyScene, taken, emptyImage));
			frameMs.add(frameTimes(renderer, scene.get(), taken, image));
		}

		times.ms += frameMs.median();
		times.drawMs += bench::medianDifference(frameMs, emptyMs);

		for(std::size_t i : items) grids[i] = cellOf(*image, set.items[i], cells[i]);
	}

	return times;
}

osg::ref_ptr<osgSlug::Atlas> gpuAtlas(const Set& set) {
	osg::ref_ptr<osgSlug::Atlas> atlas = new osgSlug::Atlas(1024);

	for(const Item& item : set.items) {
		Atlas::ShapeInfo info;

		info.curves = item.curves;
		info.autoMetrics = false;
		info.fillRule = item.rule;
		atlas->addShape(item.key, info);
	}

	atlas->build();
	atlas->packTextures();

	return atlas;
}

// A point of a GPU or osgText renderer: ns/pixel only when its draw time was resolved.
Point timedPoint(const Set& set, const std::string& name, const PageTimes& times, const test::ErrorStats& error) {
	const bool resolved = times.drawMs.resolved();

	return {set.name, name, set.items[0].frame.pixelsPerEm, resolved ? times.drawMs.value * 1e6 / double(set.pixels) : 0.0, times.ms, error, resolved};
}

Point gpuPoint(const Set& set, osgSlug::Atlas* atlas, osgSlug::HeadlessRenderer& renderer, osg::Node* emptyScene, bool gl3, bool textMode,
	osgSlug::QualityMode quality, int frames) {
	const std::vector<Cell> cells = layout(set);
	std::vector<render::Grid> grids;
	const PageTimes times = renderPages(set, cells, renderer, frames, emptyScene, [&](const std::vector<std::size_t>& items) {
		CompositeShape composite;

		for(std::size_t i : items) {
			Layer layer;
			const osg::Vec2d origin = originOnPage(cells[i], set.items[i]);

			layer.key = set.items[i].key;
			layer.scale = slug_t(set.items[i].frame.pixelsPerEm);
			layer.transform = {slug_t(origin.x()), slug_t(origin.y()), 0};
			composite.layers.push_back(layer);
		}

		osg::ref_ptr<osgSlug::ShapeDrawable> drawable;

		if(gl3) drawable = new osgSlug::GL3ShapeDrawable(atlas, composite);
		else drawable = new osgSlug::SSBOShapeDrawable(atlas, composite);

		drawable->compile();
		drawable->getOrCreateStateSet()->merge(*atlas->createDefaultStateSet());
		osgSlug::setTextMode(drawable->getOrCreateStateSet(), textMode);
		osgSlug::setQualityMode(drawable->getOrCreateStateSet(), quality);

		osg::ref_ptr<osg::Geode> geode = new osg::Geode;

		geode->addDrawable(drawable.get());

		return osg::ref_ptr<osg::Node>(geode);
	}, grids);
	const std::string name = std::string("GPU ") + (gl3 ? "GL3" : "SSBO") + (quality == osgSlug::QualityMode::Exact ? " exact" : (textMode ? " text mode" : ""));

	return timedPoint(set, name, times, errorOf(set, grids));
}

// Error of a rendering whose glyph placement is not ours: the exact coverage is recomputed on
// the frame that matches the rendered ink's centroid and area (scale and offset).
test::ErrorStats alignedError(const Item& item, const render::Grid& rendered) {
	double inkR = 0, inkE = 0, cxR = 0, cyR = 0, cxE = 0, cyE = 0;

	for(uint32_t row = 0; row < rendered.height; row++) {
		for(uint32_t col = 0; col < rendered.width; col++) {
			const double r = rendered.at(row, col);
			const double e = item.exact[std::size_t(row) * rendered.width + col];

			inkR += r;
			cxR += r * (col + 0.5);
			cyR += r * (row + 0.5);
			inkE += e;
			cxE += e * (col + 0.5);
			cyE += e * (row + 0.5);
		}
	}

	if(!(inkR > 0) || !(inkE > 0)) return test::compare(rendered, item.exact);

	const GridFrame& f = item.frame;
	const double ppem = f.pixelsPerEm * std::sqrt(inkR / inkE);
	const double emX = f.left + cxE / inkE / f.pixelsPerEm;
	const double emY = f.top - cyE / inkE / f.pixelsPerEm;
	const GridFrame matched{emX - cxR / inkR / ppem, emY + cyR / inkR / ppem, ppem, f.width, f.height};

	return test::compare(rendered, exact::coverage(item.curves, matched, item.rule));
}

Point osgTextPoint(const Set& set, osgSlug::HeadlessRenderer& renderer, osg::Node* emptyScene, osgText::Font* font, int resolution,
	const std::string& name, int frames) {
	const std::vector<Cell> cells = layout(set);
	std::vector<render::Grid> grids;
	const PageTimes times = renderPages(set, cells, renderer, frames, emptyScene, [&](const std::vector<std::size_t>& items) {
		osg::ref_ptr<osg::Geode> geode = new osg::Geode;

		for(std::size_t i : items) {
			osg::ref_ptr<osgText::Text> text = new osgText::Text;
			const osg::Vec2d origin = originOnPage(cells[i], set.items[i]);

			text->setFont(font);
			text->setFontResolution(unsigned(resolution), unsigned(resolution));
			text->setCharacterSize(float(set.items[i].frame.pixelsPerEm));
			text->setAlignment(osgText::Text::LEFT_BASE_LINE);
			text->setPosition(osg::Vec3(float(origin.x()), float(origin.y()), 0));
			text->setText(std::string(1, char(set.items[i].key.codepoint())));
			geode->addDrawable(text.get());
		}

		return osg::ref_ptr<osg::Node>(geode);
	}, grids);
	test::ErrorStats total;

	for(std::size_t i = 0; i < set.items.size(); i++) test::accumulate(total, alignedError(set.items[i], grids[i]));

	return timedPoint(set, name, times, total);
}
#endif

// ---- Output --------------------------------------------------------------------------------

void printPoint(const Point& p) {
	char time[32] = "not resolved";

	if(p.timeResolved) std::snprintf(time, sizeof time, "%.2f", p.nsPerPixel);

	std::printf("  %-12s %5.0f  %-26s %12s %9s %9.3g %9.3g %8.3g %8zu\n", p.set.c_str(), p.pixelsPerEm, p.renderer.c_str(), time,
		p.msPerFrame > 0 ? std::to_string(p.msPerFrame).substr(0, 8).c_str() : "-", p.error.meanAbs, p.error.rms, p.error.max, p.error.streaks);
}

void writeCsv(const std::string& path, const std::vector<Point>& points) {
	std::ofstream out(path);

	out << "set,renderer,pixels_per_em,ns_per_pixel,ms_per_frame,mae,rms,max_error,streaks,pixels\n";

	for(const Point& p : points) {
		out << p.set << ',' << p.renderer << ',' << p.pixelsPerEm << ',';

		if(p.timeResolved) out << p.nsPerPixel;

		out << ',' << p.msPerFrame << ',' << p.error.meanAbs << ','
			<< p.error.rms << ',' << p.error.max << ',' << p.error.streaks << ',' << p.error.pixels << '\n';
	}
}

// Mean abs error against ns per pixel, log-log, one polyline per renderer through its sizes;
// glyph set solid, Canvas set dashed.
void writePlot(const std::string& path, const std::vector<Point>& points) {
	constexpr int W = 1100, H = 760, LEFT = 80, RIGHT = 300, TOP = 40, BOTTOM = 60;
	double x0 = 1e30, x1 = 0, y0 = 1e30, y1 = 0;

	std::vector<Point> plotted;

	// A GPU draw time lost in the noise has no place on the time axis.
	for(const Point& p : points) {
		if(p.timeResolved && p.nsPerPixel > 0) plotted.push_back(p);
	}

	for(const Point& p : plotted) {
		x0 = std::min(x0, p.nsPerPixel);
		x1 = std::max(x1, p.nsPerPixel);
		y0 = std::min(y0, std::max(p.error.meanAbs, MIN_PLOTTED_ERROR));
		y1 = std::max(y1, p.error.meanAbs);
	}

	x0 = std::pow(10, std::floor(std::log10(x0)));
	x1 = std::pow(10, std::ceil(std::log10(x1)));
	y0 = std::pow(10, std::floor(std::log10(y0)));
	y1 = std::pow(10, std::ceil(std::log10(y1)));

	const auto sx = [&](double v) { return LEFT + (std::log10(v) - std::log10(x0)) / (std::log10(x1) - std::log10(x0)) * (W - LEFT - RIGHT); };
	const auto sy = [&](double v) { return H - BOTTOM - (std::log10(std::max(v, MIN_PLOTTED_ERROR)) - std::log10(y0)) / (std::log10(y1) - std::log10(y0)) * (H - TOP - BOTTOM); };

	cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, W, H);
	cairo_t* cr = cairo_create(surface);

	cairo_set_source_rgb(cr, 1, 1, 1);
	cairo_paint(cr);
	cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
	cairo_set_font_size(cr, 12);
	cairo_set_line_width(cr, 1);

	// Decade grid and labels.
	for(double v = x0; v <= x1 * 1.001; v *= 10) {
		cairo_set_source_rgb(cr, 0.85, 0.85, 0.85);
		cairo_move_to(cr, sx(v), TOP);
		cairo_line_to(cr, sx(v), H - BOTTOM);
		cairo_stroke(cr);
		cairo_set_source_rgb(cr, 0, 0, 0);
		cairo_move_to(cr, sx(v) - 12, H - BOTTOM + 18);
		cairo_show_text(cr, (std::to_string(int(std::round(std::log10(v)))) == "0" ? std::string("1") : "1e" + std::to_string(int(std::round(std::log10(v))))).c_str());
	}

	for(double v = y0; v <= y1 * 1.001; v *= 10) {
		cairo_set_source_rgb(cr, 0.85, 0.85, 0.85);
		cairo_move_to(cr, LEFT, sy(v));
		cairo_line_to(cr, W - RIGHT, sy(v));
		cairo_stroke(cr);
		cairo_set_source_rgb(cr, 0, 0, 0);
		cairo_move_to(cr, 20, sy(v) + 4);
		cairo_show_text(cr, ("1e" + std::to_string(int(std::round(std::log10(v))))).c_str());
	}

	cairo_move_to(cr, LEFT + 120, H - 15);
	cairo_show_text(cr, "time per pixel (ns, log)   -   solid: DejaVu ASCII, dashed: Canvas set; dots: 8, 16, 32, 64, 256 px/em");
	cairo_move_to(cr, LEFT, 25);
	cairo_show_text(cr, "mean abs error vs exact coverage (log) against run time");

	std::vector<std::string> renderers;

	for(const Point& p : plotted) {
		if(std::find(renderers.begin(), renderers.end(), p.renderer) == renderers.end()) renderers.push_back(p.renderer);
	}

	for(std::size_t r = 0; r < renderers.size(); r++) {
		// Distinct hues around the wheel.
		const double hue = double(r) / double(renderers.size()) * 6.0;
		const double red = std::clamp(std::fabs(hue - 3) - 1, 0.0, 1.0) * 0.85;
		const double green = std::clamp(2 - std::fabs(hue - 2), 0.0, 1.0) * 0.75;
		const double blue = std::clamp(2 - std::fabs(hue - 4), 0.0, 1.0) * 0.9;

		for(const char* set : {"DejaVu ASCII", "Canvas set"}) {
			std::vector<const Point*> line;

			for(const Point& p : plotted) {
				if(p.renderer == renderers[r] && p.set == set) line.push_back(&p);
			}

			const double dash = 5;

			cairo_set_source_rgb(cr, red, green, blue);
			cairo_set_dash(cr, &dash, std::strcmp(set, "Canvas set") == 0 ? 1 : 0, 0);
			cairo_set_line_width(cr, 1.5);

			for(std::size_t i = 0; i < line.size(); i++) {
				if(i == 0) cairo_move_to(cr, sx(line[i]->nsPerPixel), sy(line[i]->error.meanAbs));
				else cairo_line_to(cr, sx(line[i]->nsPerPixel), sy(line[i]->error.meanAbs));
			}

			cairo_stroke(cr);
			cairo_set_dash(cr, nullptr, 0, 0);

			for(const Point* p : line) {
				cairo_arc(cr, sx(p->nsPerPixel), sy(p->error.meanAbs), 2 + std::log2(p->pixelsPerEm / 8) * 0.8, 0, 2 * 3.14159265358979);
				cairo_fill(cr);
			}
		}

		cairo_rectangle(cr, W - RIGHT + 15, TOP + 18 * double(r), 14, 10);
		cairo_fill(cr);
		cairo_set_source_rgb(cr, 0, 0, 0);
		cairo_move_to(cr, W - RIGHT + 35, TOP + 18 * double(r) + 10);
		cairo_show_text(cr, renderers[r].c_str());
	}

	cairo_destroy(cr);
	cairo_surface_write_to_png(surface, path.c_str());
	cairo_surface_destroy(surface);
}

std::vector<double> parseSizes(const std::string& list) {
	std::vector<double> sizes;
	std::size_t at = 0;

	while(at < list.size()) {
		const std::size_t comma = list.find(',', at);

		sizes.push_back(std::atof(list.substr(at, comma - at).c_str()));
		at = comma == std::string::npos ? list.size() : comma + 1;
	}

	return sizes;
}

} // namespace

int main(int argc, char** argv) {
	std::string outDir = "out";
	std::vector<double> sizes = {8, 16, 32, 64, 256};
	int frames = 5;

	for(int i = 1; i < argc; i++) {
		if(!std::strcmp(argv[i], "--out") && i + 1 < argc) outDir = argv[++i];
		else if(!std::strcmp(argv[i], "--sizes") && i + 1 < argc) sizes = parseSizes(argv[++i]);
		else if(!std::strcmp(argv[i], "--frames") && i + 1 < argc) frames = std::max(1, std::atoi(argv[++i]));
		else {
			std::fprintf(stderr, "usage: slughorn_bench_accuracy [--out DIR] [--sizes 8,16,...] [--frames N]\n");
			return 2;
		}
	}

	std::printf("slughorn_bench_accuracy: %s; build %s; CPU best of 3, GPU median of %d frames (up to %d to resolve a draw time)\n",
		bench::describeMachine().c_str(), SLUGHORN_BUILD_TYPE, frames, frames * MAX_FRAME_FACTOR);

	const std::string fontPath = SLUGHORN_DATA_DIR "/DejaVuSans.ttf";
	Atlas font;

	freetype::loadAsciiFont(fontPath, font);

	std::vector<std::pair<Key, Curves>> glyphs;

	for(const Shape& s : font.shapes()) {
		if(!s.curves.empty()) glyphs.emplace_back(s.key, s.curves);
	}

	const std::vector<std::pair<Key, Curves>> canvas = {{Key("stroked rounded rect"), test::strokedRoundedRect()},
		{Key("rounded rect"), test::roundedRectangle(0.1, 0.2, 0.9, 0.7, 0.15)},
		{Key("ring"), test::joined(test::circle(0.5, 0.5, 0.45, 16), test::circle(0.5, 0.5, 0.3, 16, true))},
		{Key("thin ring"), test::joined(test::circle(0.5, 0.5, 0.45, 16), test::circle(0.5, 0.5, 0.44, 16, true))}};
	const std::vector<std::pair<std::string, Placement>> placements = {{"CPU banded (automatic)", {}},
		{"CPU banded uniform 8", [](const Curves& c) { return Atlas::computeUniformSplits(c, 8, 8); }},
		{"CPU banded adaptive 8", [](const Curves& c) { return Atlas::computeAdaptiveSplits(c, 8, 8); }},
		{"CPU banded cost 8", [](const Curves& c) { return Atlas::computeCostSplits(c, 8, 8); }}};
	std::vector<Point> points;
#if SLUGHORN_BENCH_GL
	const auto renderer = std::make_unique<osgSlug::HeadlessRenderer>(PAGE, PAGE, 4.3);
	const osg::ref_ptr<osgText::Font> osgTextFont = osgText::readRefFontFile(fontPath);

	renderer->camera()->setProjectionMatrixAsOrtho(0, PAGE, 0, PAGE, -1, 1);

	// An empty page is measured beside every page; this first one tells the reader its cost.
	osg::ref_ptr<osg::Image> emptyImage;
	const osg::ref_ptr<osg::Node> emptyScene = new osg::Geode;
	const bench::Timings emptyPage = frameTimes(*renderer, emptyScene.get(), std::max(frames, 20), emptyImage);

	std::printf("GPU: %s on %s; %dx%d pages; an empty page (clear + read-back) takes %s ms (median [p10 .. p90] of %zu frames);"
		" the one measured beside each page is subtracted from its GPU and osgText time\n", renderer->context()->glRenderer().c_str(),
		renderer->context()->eglPlatform().c_str(), PAGE, PAGE, emptyPage.medianAndSpread().c_str(), emptyPage.count());
#endif

	std::printf("  %-12s %5s  %-26s %12s %9s %9s %9s %8s %8s\n", "set", "px/em", "renderer", "ns/pixel", "ms/frame", "MAE", "RMS", "max", "streaks");

	for(double ppem : sizes) {
		for(const auto& [setName, shapes] : {std::pair{std::string("DejaVu ASCII"), glyphs}, std::pair{std::string("Canvas set"), canvas}}) {
			const Set set = makeSet(setName, shapes, ppem);
			const auto add = [&](const Point& p) {
				printPoint(p);
				std::fflush(stdout);
				points.push_back(p);
			};

			for(const auto& [name, place] : placements) add(cpuPoint(set, name, place, true));

			add(cpuPoint(set, "CPU all curves", {}, false));
			add(cpuPoint(set, "CPU exact", {}, true, render::Quality::Exact));
			add(freetypePoint(set));
			add(cairoPoint(set, CAIRO_ANTIALIAS_DEFAULT, "Cairo (default AA)"));
			add(cairoPoint(set, CAIRO_ANTIALIAS_BEST, "Cairo (best AA)"));
#if SLUGHORN_BENCH_GL
			const osg::ref_ptr<osgSlug::Atlas> atlas = gpuAtlas(set);

			for(bool gl3 : {false, true}) {
				for(bool textMode : {false, true}) add(gpuPoint(set, atlas.get(), *renderer, emptyScene.get(), gl3, textMode, osgSlug::QualityMode::Rays, frames));

				add(gpuPoint(set, atlas.get(), *renderer, emptyScene.get(), gl3, false, osgSlug::QualityMode::Exact, frames));
			}

			if(setName == "DejaVu ASCII") {
				add(osgTextPoint(set, *renderer, emptyScene.get(), osgTextFont.get(), int(ppem), "osgText 1x", frames));
				add(osgTextPoint(set, *renderer, emptyScene.get(), osgTextFont.get(), std::max(2, int(ppem / 8)), "osgText 8x magnified", frames));
			}
#endif
		}
	}

	std::filesystem::create_directories(outDir);
	writeCsv(outDir + "/accuracy.csv", points);
	writePlot(outDir + "/accuracy.png", points);
	std::printf("wrote %s/accuracy.csv and %s/accuracy.png\n", outDir.c_str(), outDir.c_str());

	return 0;
}
