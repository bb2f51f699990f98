#pragma once

#include <cstddef>
#include <optional>
#include <string>

namespace slughorn::cli {

// What a command reports on stderr while it works: a bar for counted steps and a line for each
// stage (building, writing). On with --progress, off with --quiet, otherwise on when stderr is a
// terminal.
class Progress {
public:
	// `forced`: what --progress (true) or --quiet (false) chose, if either was given.
	explicit Progress(std::optional<bool> forced);

	bool enabled() const noexcept { return _enabled; }

	// The bar "[####    ] done/total what", redrawn in place; ends its line when done == total.
	void count(std::size_t done, std::size_t total, const char* what);

	// One stage of the work, on a line of its own ("building the atlas of 95 shapes").
	void stage(const std::string& what);

private:
	bool _enabled;
};

// Takes --progress and --quiet at args[i] into `choice`; false for any other argument. Giving both
// is a UsageError.
bool progressOption(const std::string& arg, std::optional<bool>& choice);

} // namespace slughorn::cli

// The help lines of the two options, a literal that the help texts of the commands that take them
// end with.
#define SLUGHORN_CLI_PROGRESS_HELP \
	"  --progress              progress on stderr: a bar while loading, a line per stage (building,\n" \
	"                          writing); shown anyway when stderr is a terminal\n" \
	"  --quiet                 no progress, not even on a terminal\n"
