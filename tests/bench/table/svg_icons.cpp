// SVG import against librsvg: every SVG of an icon theme imported with slughorn::svg, drawn by
// the CPU composite renderer and by rsvg-convert (an independent renderer) at each size on white,
// compared per icon (mean and max absolute channel error). Prints one line per icon and size,
// the count within 0.02 MAE, and the worst icons with the import's warnings (their unsupported
// features). `./build.sh bench svg_icons`; the default suite runs it on a few icons.
//
//   --dir DIR     icon root searched recursively for *.svg (default: Adwaita's scalable icons,
//                 Debian's adwaita-icon-theme)
//   --sizes A,B   pixel sizes (default 48,256)
//   --limit N     only the first N icons (sorted by path)
//   --worst K     how many worst icons to list (default 15)

#include <algorithm>
#include <cairo.h>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <unistd.h>
#include <vector>

#include <slughorn/composite_render.hpp>
#include <slughorn/svg.hpp>

#include "../measure/machine.hpp"

namespace {

using namespace slughorn;

constexpr double GOOD_MAE = 0.02;
constexpr const char* DEFAULT_DIR = "/usr/share/icons/Adwaita/scalable";

struct Options {
	std::string dir = DEFAULT_DIR;
	std::vector<uint32_t> sizes = {48, 256};
	std::size_t limit = 0;
	std::size_t worst = 15;
};

struct Result {
	std::string icon;
	uint32_t size = 0;
	double mae = 0;
	double max = 0;
	std::string problem; // why there is no comparison (import or reference failed)
};

// RGB in [0, 1] per pixel, row-major, top row first.
using Rgb = std::vector<double>;

// Our picture: the composite over white, the viewport's em box [0, 1] x [0, h/w].
Rgb renderOurs(const Atlas& atlas, const svg::ImportResult& imported, uint32_t width, uint32_t height) {
	GridFrame frame;

	frame.left = 0;
	frame.top = imported.height / imported.width;
	frame.pixelsPerEm = width;
	frame.width = width;
	frame.height = height;

	const render::ColorGrid grid = render::renderComposite(atlas, *atlas.getComposite(imported.key), frame);
	Rgb out;

	out.reserve(grid.pixels.size() * 3);

	for(const Color& c : grid.pixels) {
		// Premultiplied over white.
		for(slug_t v : {c.r, c.g, c.b}) out.push_back(std::clamp(double(v) + (1 - double(c.a)), 0.0, 1.0));
	}

	return out;
}

// librsvg's picture at the same size on white, or empty when rsvg-convert fails.
Rgb renderReference(const std::string& svg, uint32_t width, uint32_t height, const std::string& scratch) {
	const std::string command = "rsvg-convert -w " + std::to_string(width) + " -h " + std::to_string(height) +
		" -b white -o '" + scratch + "' '" + svg + "' 2>/dev/null";

	if(std::system(command.c_str()) != 0) return {};

	cairo_surface_t* surface = cairo_image_surface_create_from_png(scratch.c_str());
	Rgb out;

	if(cairo_surface_status(surface) == CAIRO_STATUS_SUCCESS && uint32_t(cairo_image_surface_get_width(surface)) == width &&
		uint32_t(cairo_image_surface_get_height(surface)) == height) {
		cairo_surface_flush(surface);

		const unsigned char* data = cairo_image_surface_get_data(surface);
		const int stride = cairo_image_surface_get_stride(surface);

		for(uint32_t row = 0; row < height; row++) {
			for(uint32_t col = 0; col < width; col++) {
				uint32_t pixel;

				std::memcpy(&pixel, data + std::size_t(row) * std::size_t(stride) + col * 4, 4);

				// On white the image is opaque: premultiplied equals straight.
				for(int shift : {16, 8, 0}) out.push_back(((pixel >> shift) & 0xff) / 255.0);
			}
		}
	}

	cairo_surface_destroy(surface);

	return out;
}

std::vector<std::string> findIcons(const Options& options) {
	std::vector<std::string> icons;

	for(const auto& entry : std::filesystem::recursive_directory_iterator(options.dir)) {
		// Themes link one picture under many names: each file once.
		if(entry.is_regular_file() && !entry.is_symlink() && entry.path().extension() == ".svg") icons.push_back(entry.path().string());
	}

	std::sort(icons.begin(), icons.end());

	if(options.limit && icons.size() > options.limit) icons.resize(options.limit);

	return icons;
}

Options parse(int argc, char** argv) {
	Options o;

	for(int i = 1; i < argc; i++) {
		const std::string arg = argv[i];
		const bool value = i + 1 < argc;

		if(arg == "--dir" && value) o.dir = argv[++i];
		else if(arg == "--limit" && value) o.limit = std::size_t(std::max(1, std::atoi(argv[++i])));
		else if(arg == "--worst" && value) o.worst = std::size_t(std::max(0, std::atoi(argv[++i])));
		else if(arg == "--sizes" && value) {
			o.sizes.clear();

			std::stringstream list(argv[++i]);

			for(std::string item; std::getline(list, item, ',');) o.sizes.push_back(uint32_t(std::max(1, std::atoi(item.c_str()))));
		} else {
			std::fprintf(stderr, "usage: %s [--dir DIR] [--sizes A,B] [--limit N] [--worst K]\n", argv[0]);
			std::exit(2);
		}
	}

	return o;
}

std::string relative(const std::string& path, const std::string& root) {
	return std::filesystem::relative(path, root).string();
}

} // namespace

int main(int argc, char** argv) {
	const Options options = parse(argc, argv);

	if(std::system("rsvg-convert --version > /dev/null 2>&1") != 0) {
		std::fprintf(stderr, "svg_icons: rsvg-convert not found (Debian package librsvg2-bin)\n");
		return 1;
	}

	if(!std::filesystem::is_directory(options.dir)) {
		std::fprintf(stderr, "svg_icons: no icon directory %s (Debian package adwaita-icon-theme)\n", options.dir.c_str());
		return 1;
	}

	const std::vector<std::string> icons = findIcons(options);
	const std::string scratch = (std::filesystem::temp_directory_path() / ("slughorn_svg_icons_" + std::to_string(getpid()) + ".png")).string();

	std::printf("# svg_icons: %s, %s build, %u threads; %zu icons under %s; reference: rsvg-convert (librsvg)\n",
		slughorn::bench::describeMachine().c_str(), SLUGHORN_BUILD_TYPE, std::thread::hardware_concurrency(), icons.size(),
		options.dir.c_str());
	std::printf("# icon size mae max warnings\n");

	std::vector<Result> results;
	std::map<std::string, std::vector<std::string>> warnings;
	const auto start = std::chrono::steady_clock::now();

	for(const std::string& icon : icons) {
		const std::string name = relative(icon, options.dir);
		Atlas atlas;
		svg::ImportResult imported;
		std::string problem;

		try {
			imported = svg::importSvgFile(atlas, icon);
			atlas.build();
		} catch(const std::exception& e) {
			problem = std::string("import failed: ") + e.what();
		}

		for(const std::string& w : imported.warnings) warnings[name].push_back(w.substr(w.find(": ") + 2));

		for(uint32_t size : options.sizes) {
			Result r;

			r.icon = name;
			r.size = size;
			r.problem = problem;

			if(problem.empty()) {
				const uint32_t height = uint32_t(std::max(1.0, std::round(size * imported.height / imported.width)));
				const Rgb ours = renderOurs(atlas, imported, size, height);
				const Rgb reference = renderReference(icon, size, height, scratch);

				if(reference.size() != ours.size()) {
					r.problem = "rsvg-convert failed";
				} else {
					for(std::size_t i = 0; i < ours.size(); i++) {
						const double e = std::fabs(ours[i] - reference[i]);

						r.mae += e;
						r.max = std::max(r.max, e);
					}

					r.mae /= double(ours.size());
				}
			}

			std::printf("%s %u %.4f %.3f %zu%s%s\n", name.c_str(), size, r.mae, r.max, imported.warnings.size(),
				r.problem.empty() ? "" : " ", r.problem.c_str());
			results.push_back(r);
		}
	}

	std::filesystem::remove(scratch);

	const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

	std::printf("\n# summary (%.1f s)\n", seconds);

	for(uint32_t size : options.sizes) {
		std::size_t compared = 0, good = 0, withWarnings = 0, goodWithout = 0, without = 0;
		double sum = 0;

		for(const Result& r : results) {
			if(r.size != size || !r.problem.empty()) continue;

			const bool warned = warnings.count(r.icon) != 0;

			compared++;
			good += r.mae <= GOOD_MAE;
			sum += r.mae;
			withWarnings += warned;
			without += !warned;
			goodWithout += !warned && r.mae <= GOOD_MAE;
		}

		std::printf("%u px: %zu icons compared, %zu within %.2f MAE (%zu of the %zu without warnings), mean MAE %.4f, %zu with "
					"warnings\n",
			size, compared, good, GOOD_MAE, goodWithout, without, compared ? sum / double(compared) : 0.0, withWarnings);
	}

	std::vector<const Result*> order;

	for(const Result& r : results) order.push_back(&r);

	std::sort(order.begin(), order.end(), [](const Result* a, const Result* b) {
		return !a->problem.empty() != !b->problem.empty() ? !a->problem.empty() : a->mae > b->mae;
	});

	std::printf("\n# worst %zu (icon size mae max: warnings)\n", std::min(options.worst, order.size()));

	for(std::size_t i = 0; i < std::min(options.worst, order.size()); i++) {
		const Result& r = *order[i];
		std::string why = r.problem;

		for(const std::string& w : warnings[r.icon]) why += (why.empty() ? "" : "; ") + w;

		std::printf("%s %u %.4f %.3f: %s\n", r.icon.c_str(), r.size, r.mae, r.max, why.empty() ? "(no warnings)" : why.c_str());
	}

	return 0;
}
