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
#include "sheet_command.hpp"
#include "svg_command.hpp"
#include "text_command.hpp"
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
	{"text", "shaped text rendered to a PNG (or its curves as SVG)", slughorn::cli::TEXT_SYNOPSIS, slughorn::cli::TEXT_HELP,
		slughorn::cli::runText},
	{"sheet", "every shape of an atlas in a labelled grid (PNG)", slughorn::cli::SHEET_SYNOPSIS, slughorn::cli::SHEET_HELP,
		slughorn::cli::runSheet},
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
		   "       slughorn <command> --help\n"
		   "       slughorn --version\n\n"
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

	if(args[0] == "--version") {
		std::cout << "slughorn " SLUGHORN_VERSION "\n";
		return EXIT_SUCCESS;
	}

	if(isHelp(args[0]) || args[0] == "help") {
		if(args.size() == 1) {
			printUsage(std::cout);
			return EXIT_SUCCESS;
		}

		const Subcommand* topic = findSubcommand(args[1]);

		if(!topic || args.size() > 2) {
			std::cerr << "slughorn: " << (topic ? "help takes one command" : "no command '" + args[1] + "' to help with") << "\n";
			printUsage(std::cerr);
			return EXIT_USAGE;
		}

		std::cout << topic->help;
		return EXIT_SUCCESS;
	}

	const Subcommand* command = findSubcommand(args[0]);

	if(!command) {
		std::cerr << "slughorn: unknown command '" << args[0] << "'\n";
		printUsage(std::cerr);
		return EXIT_USAGE;
	}

	// A command's parser throws HelpRequested where -h or --help stands as an option.
	try {
		return command->run({args.begin() + 1, args.end()});
	} catch(const slughorn::cli::HelpRequested&) {
		std::cout << command->help;
		return EXIT_SUCCESS;
	} catch(const slughorn::cli::UsageError& error) {
		std::cerr << "slughorn " << command->name << ": " << error.what() << "\n"
				  << "usage: slughorn " << command->synopsis << "\n";
		return EXIT_USAGE;
	} catch(const std::exception& error) {
		std::cerr << "slughorn " << command->name << ": error: " << error.what() << "\n";
		return EXIT_FAILURE;
	}
}
