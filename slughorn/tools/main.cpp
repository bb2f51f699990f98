// slughorn: the command-line tool. Exit codes: 0 success, 1 failure, 2 malformed command line.

#include <cstdlib>
#include <exception>
#include <iostream>
#include <string>
#include <string_view>
#include <vector>

#include "convert_command.hpp"
#include "font_command.hpp"
#include "info_command.hpp"
#include "list_command.hpp"
#include "render_command.hpp"
#include "svg_command.hpp"
#ifdef SLUGHORN_HAS_SVG
#include "svg_import_command.hpp"
#endif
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
	{"info", "atlas summary, or one shape or composite in detail", slughorn::cli::INFO_SYNOPSIS, slughorn::cli::INFO_HELP,
		slughorn::cli::runInfo},
	{"list", "list the keys of shapes and composites", slughorn::cli::LIST_SYNOPSIS, slughorn::cli::LIST_HELP, slughorn::cli::runList},
	{"render", "render a shape or composite to a PNG", slughorn::cli::RENDER_SYNOPSIS, slughorn::cli::RENDER_HELP,
		slughorn::cli::runRender},
	{"svg", "a shape's decoded curves and bands as SVG", slughorn::cli::SVG_SYNOPSIS, slughorn::cli::SVG_HELP, slughorn::cli::runSvg},
	{"font", "pack font glyphs into a new atlas file or append them to one", slughorn::cli::FONT_SYNOPSIS, slughorn::cli::FONT_HELP, slughorn::cli::runFont},
	{"convert", "any readable atlas to .slug or .slugb", slughorn::cli::CONVERT_SYNOPSIS, slughorn::cli::CONVERT_HELP,
		slughorn::cli::runConvert},
#ifdef SLUGHORN_HAS_SVG
	{"svg-import", "SVG files into a new atlas file, one composite each", slughorn::cli::SVG_IMPORT_SYNOPSIS,
		slughorn::cli::SVG_IMPORT_HELP, slughorn::cli::runSvgImport},
#endif
};

void printUsage(std::ostream& out) {
	out << "usage: slughorn <command> [arguments]\n"
		   "       slughorn <command> --help\n\n"
		   "commands:\n";

	for(const Subcommand& command : SUBCOMMANDS) out << "  " << command.name << std::string(command.name.size() < 10 ? 10 - command.name.size() : 1, ' ') << command.summary << "\n";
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
