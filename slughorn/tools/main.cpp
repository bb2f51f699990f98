// slughorn: the command-line tool. Exit codes: 0 success, 1 failure, 2 malformed command line.

#include <cstdlib>
#include <exception>
#include <iostream>
#include <string>
#include <string_view>
#include <vector>

#include "render_command.hpp"
#include "usage_error.hpp"

namespace {

constexpr int EXIT_USAGE = 2;

struct Subcommand {
	std::string_view name;
	std::string_view summary;
	const char* synopsis;
	const char* help;
	int (*run)(const std::vector<std::string>& args);
};

const Subcommand SUBCOMMANDS[] = {
	{"render", "render a font glyph to a grayscale PNG", slughorn::cli::RENDER_SYNOPSIS, slughorn::cli::RENDER_HELP,
		slughorn::cli::runRender},
};

void printUsage(std::ostream& out) {
	out << "usage: slughorn <command> [arguments]\n"
		   "       slughorn <command> --help\n\n"
		   "commands:\n";

	for(const Subcommand& command : SUBCOMMANDS) out << "  " << command.name << "    " << command.summary << "\n";
}

const Subcommand* findSubcommand(std::string_view name) {
	for(const Subcommand& command : SUBCOMMANDS) {
		if(command.name == name) return &command;
	}

	return nullptr;
}

bool isHelp(std::string_view arg) {
	return arg == "-h" || arg == "--help";
}

} // namespace

int main(int argc, char** argv) {
	const std::vector<std::string> args(argv + 1, argv + argc);

	if(args.empty()) {
		printUsage(std::cerr);
		return EXIT_USAGE;
	}

	if(isHelp(args[0]) || args[0] == "help") {
		const Subcommand* topic = args.size() > 1 ? findSubcommand(args[1]) : nullptr;

		if(topic) std::cout << topic->help;
		else printUsage(std::cout);

		return EXIT_SUCCESS;
	}

	const Subcommand* command = findSubcommand(args[0]);

	if(!command) {
		std::cerr << "slughorn: unknown command '" << args[0] << "'\n";
		printUsage(std::cerr);
		return EXIT_USAGE;
	}

	const std::vector<std::string> rest(args.begin() + 1, args.end());

	for(const std::string& arg : rest) {
		if(isHelp(arg)) {
			std::cout << command->help;
			return EXIT_SUCCESS;
		}
	}

	try {
		return command->run(rest);
	} catch(const slughorn::cli::UsageError& error) {
		std::cerr << "slughorn " << command->name << ": " << error.what() << "\n"
				  << "usage: slughorn " << command->synopsis << "\n";
		return EXIT_USAGE;
	} catch(const std::exception& error) {
		std::cerr << "slughorn " << command->name << ": error: " << error.what() << "\n";
		return EXIT_FAILURE;
	}
}
