#include "progress.hpp"

#include <unistd.h>

#include <iostream>

#include "usage_error.hpp"

namespace slughorn::cli {

namespace {

constexpr std::size_t BAR_WIDTH = 40;

} // namespace

Progress::Progress(std::optional<bool> forced): _enabled(forced ? *forced : isatty(STDERR_FILENO) != 0) {}

void Progress::count(std::size_t done, std::size_t total, const char* what) {
	if(!_enabled) return;

	const std::size_t filled = total ? BAR_WIDTH * done / total : BAR_WIDTH;

	std::cerr << "\r[" << std::string(filled, '#') << std::string(BAR_WIDTH - filled, ' ') << "] " << done << "/" << total << " " << what
			  << (done == total ? "\n" : "") << std::flush;
}

void Progress::stage(const std::string& what) {
	if(_enabled) std::cerr << what << "\n";
}

bool progressOption(const std::string& arg, std::optional<bool>& choice) {
	if(arg != "--progress" && arg != "--quiet") return false;

	const bool progress = arg == "--progress";

	if(choice && *choice != progress) throw UsageError("--progress and --quiet exclude each other");

	choice = progress;

	return true;
}

} // namespace slughorn::cli
