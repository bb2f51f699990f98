// Checks a demo's PNGs: each one against its expected image (the CPU renderer's image of the same
// scene, or a committed reference), channel by channel, and that each holds drawn ink at all.
//
//   demo_compare [--tolerance N] [--min-ink N] GOT WANT [GOT WANT ...]
//
// --tolerance: the largest difference allowed in any channel, in 1/255 steps (default 2).
// --min-ink: the fewest pixels of GOT that must differ from its corner pixel (the background) by
// more than 32/255 in some channel (default 100): a blank image never passes.
// With SLUGHORN_UPDATE_REFERENCES=1 in the environment, each WANT is overwritten by its GOT
// (to regenerate committed references after an intended change; review the images).

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <osg/Image>
#include <osgDB/ReadFile>

namespace {

int usage(const char* why) {
	std::fprintf(stderr, "demo_compare: %s\nusage: demo_compare [--tolerance N] [--min-ink N] GOT WANT [GOT WANT ...]\n", why);

	return 2;
}

// One pair: true when GOT matches WANT within `tolerance` and has at least `minInk` ink pixels.
bool check(const std::string& gotPath, const std::string& wantPath, int tolerance, int minInk) {
	osg::ref_ptr<osg::Image> got = osgDB::readImageFile(gotPath);
	osg::ref_ptr<osg::Image> want = osgDB::readImageFile(wantPath);

	if(!got || !want) {
		std::printf("FAIL %s: cannot read %s\n", gotPath.c_str(), !got ? gotPath.c_str() : wantPath.c_str());

		return false;
	}

	if(got->s() != want->s() || got->t() != want->t() || got->getPixelFormat() != want->getPixelFormat() || got->getDataType() != GL_UNSIGNED_BYTE || want->getDataType() != GL_UNSIGNED_BYTE) {
		std::printf("FAIL %s: %dx%d (format 0x%x) vs %s %dx%d (format 0x%x)\n", gotPath.c_str(), got->s(), got->t(), got->getPixelFormat(), wantPath.c_str(), want->s(),
			want->t(), want->getPixelFormat());

		return false;
	}

	const unsigned int channels = osg::Image::computeNumComponents(got->getPixelFormat());
	int worst = 0;
	long over = 0;
	long ink = 0;
	const unsigned char* corner = got->data(0, 0);

	for(int row = 0; row < got->t(); row++) {
		for(int col = 0; col < got->s(); col++) {
			const unsigned char* g = got->data(col, row);
			const unsigned char* w = want->data(col, row);
			int pixelWorst = 0;
			int fromBackground = 0;

			for(unsigned int c = 0; c < channels; c++) {
				pixelWorst = std::max(pixelWorst, std::abs(int(g[c]) - int(w[c])));
				fromBackground = std::max(fromBackground, std::abs(int(g[c]) - int(corner[c])));
			}

			worst = std::max(worst, pixelWorst);
			over += pixelWorst > tolerance;
			ink += fromBackground > 32;
		}
	}

	const bool ok = worst <= tolerance && ink >= minInk;

	std::printf("%s %s vs %s: max difference %d/255 (%ld pixels over %d), %ld ink pixels (need %d)\n", ok ? "ok" : "FAIL", gotPath.c_str(), wantPath.c_str(), worst, over,
		tolerance, ink, minInk);

	return ok;
}

} // namespace

int main(int argc, char** argv) {
	int tolerance = 2;
	int minInk = 100;
	std::vector<std::string> paths;

	for(int i = 1; i < argc; i++) {
		const std::string arg = argv[i];

		if((arg == "--tolerance" || arg == "--min-ink") && i + 1 < argc) (arg == "--tolerance" ? tolerance : minInk) = std::atoi(argv[++i]);
		else if(arg.starts_with("--")) return usage(("unknown option " + arg).c_str());
		else paths.push_back(arg);
	}

	if(paths.empty() || paths.size() % 2 != 0) return usage("GOT WANT pairs expected");

	const char* update = std::getenv("SLUGHORN_UPDATE_REFERENCES");
	bool ok = true;

	for(std::size_t i = 0; i < paths.size(); i += 2) {
		if(update && std::string(update) == "1") {
			std::filesystem::copy_file(paths[i], paths[i + 1], std::filesystem::copy_options::overwrite_existing);
			std::printf("updated %s from %s\n", paths[i + 1].c_str(), paths[i].c_str());
		}

		ok = check(paths[i], paths[i + 1], tolerance, minInk) && ok;
	}

	return ok ? 0 : 1;
}
