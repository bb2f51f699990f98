#pragma once

#include <stdexcept>

namespace slughorn::cli {

// A malformed command line (exit code 2, with the subcommand's usage), as opposed to a failure
// while doing the work (exit code 1).
class UsageError : public std::runtime_error {
public:
	using std::runtime_error::runtime_error;
};

// -h or --help where the command line has an option (not an option's value): the subcommand's
// help is printed instead of running it (exit code 0).
class HelpRequested {};

} // namespace slughorn::cli
