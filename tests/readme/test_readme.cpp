// README.md checked against the project (issue 17): every build.sh mode, CMake option, CLI command
// and option and osgdb_slug option that it names exists, and every build.sh mode, CLI command,
// CMake option and plugin option is in it; the gallery (./build.sh gallery) runs every program of
// examples/ and the README opens with its picture. The real sets are read at test time (build.sh, the CMakeLists.txt
// files, the built CLI's help, the loaded plugin's supportedOptions()), so a new mode, option or
// command needs no change here, only its words in the README.

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <regex>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#ifdef SLUGHORN_CLI_PATH
#include "run_cli.hpp"
#endif

#ifdef OSGDB_SLUG_LIBRARY_PATH
#include <osgDB/Registry>
#endif

namespace {

namespace fs = std::filesystem;

const fs::path SOURCE_DIR = SLUGHORN_SOURCE_DIR;

std::vector<std::string> readLines(const fs::path& path) {
	std::ifstream in(path);

	if(!in) throw std::runtime_error("cannot read " + path.string());

	std::vector<std::string> lines;

	for(std::string line; std::getline(in, line);) lines.push_back(line);

	return lines;
}

// "<file relative to the source tree>:<line>", where a name was found.
std::string place(const fs::path& file, std::size_t line) {
	return fs::relative(file, SOURCE_DIR).string() + ":" + std::to_string(line);
}

// The first capture group of every match of `pattern` in `text`.
std::vector<std::string> captures(const std::string& text, const std::regex& pattern) {
	std::vector<std::string> found;

	for(auto it = std::sregex_iterator(text.begin(), text.end(), pattern); it != std::sregex_iterator(); ++it)
		found.push_back((*it)[1].str());

	return found;
}

std::string join(const std::set<std::string>& names) {
	std::string list;

	for(const std::string& name : names) list += (list.empty() ? "" : ", ") + name;

	return list;
}

// A map's keys, listed for a message.
template<typename Map> std::string keys(const Map& map) {
	std::set<std::string> names;

	for(const auto& entry : map) names.insert(entry.first);

	return join(names);
}

// A "--word" not inside a longer word ("a--b" is none).
const std::regex LONG_OPTION(R"((?:^|[^\w-])(--[a-z][a-z0-9-]*))");

// ---------------------------------------------------------------------------
// README.md: its lines, its code (where names are written) and its "## " sections
// ---------------------------------------------------------------------------

struct Code {
	std::size_t line; // 1-based
	std::string text; // one line of a fenced block, or the part of a code span on one line
};

struct Readme {
	std::vector<std::string> lines;
	std::vector<Code> code;
	std::vector<std::pair<std::size_t, std::string>> headings; // line, title of each "## " heading

	// "README.md:<line> (## <section>)".
	std::string where(std::size_t line) const {
		std::string section = "top";

		for(const auto& [headingLine, title] : headings) {
			if(headingLine <= line) section = "## " + title;
		}

		return place(SOURCE_DIR / "README.md", line) + " (" + section + ")";
	}

	// The lines [first, last) of the section whose title starts with `title`.
	std::optional<std::pair<std::size_t, std::size_t>> section(std::string_view title) const {
		for(std::size_t i = 0; i < headings.size(); i++) {
			if(headings[i].second.starts_with(title))
				return std::pair(headings[i].first, i + 1 < headings.size() ? headings[i + 1].first : lines.size() + 1);
		}

		return std::nullopt;
	}
};

Readme loadReadme() {
	Readme readme;
	readme.lines = readLines(SOURCE_DIR / "README.md");
	bool fenced = false;
	bool inSpan = false;

	for(std::size_t i = 0; i < readme.lines.size(); i++) {
		const std::string& line = readme.lines[i];
		const std::size_t number = i + 1;

		if(line.find_first_not_of(' ') != std::string::npos && line.compare(line.find_first_not_of(' '), 3, "```") == 0) {
			fenced = !fenced;
			inSpan = false;
			continue;
		}

		if(fenced) {
			readme.code.push_back({number, line});
			continue;
		}

		if(line.starts_with("## ")) readme.headings.emplace_back(number, line.substr(3));

		// A code span may go on over a line break, but not past its paragraph.
		if(line.find_first_not_of(" \t") == std::string::npos) inSpan = false;

		std::string span;

		for(const char c : line) {
			if(c == '`') {
				if(inSpan && !span.empty()) readme.code.push_back({number, span});

				span.clear();
				inSpan = !inSpan;
			} else if(inSpan) span += c;
		}

		if(inSpan && !span.empty()) readme.code.push_back({number, span});
	}

	return readme;
}

const Readme& readme() {
	static const Readme loaded = loadReadme();

	return loaded;
}

// A name the README uses and where.
struct Mention {
	std::string name;
	std::string where;
};

// The first capture group of `pattern` in every piece of the README's code.
std::vector<Mention> codeMentions(const std::regex& pattern) {
	std::vector<Mention> mentions;

	for(const Code& code : readme().code) {
		for(std::string& name : captures(code.text, pattern)) mentions.push_back({std::move(name), readme().where(code.line)});
	}

	return mentions;
}

// The first capture group of `pattern` on the README's lines [first, last) (tables, which are not code).
std::vector<Mention> lineMentions(const std::regex& pattern, std::size_t first = 1, std::size_t last = SIZE_MAX) {
	std::vector<Mention> mentions;

	for(std::size_t number = first; number < last && number <= readme().lines.size(); number++) {
		for(std::string& name : captures(readme().lines[number - 1], pattern)) mentions.push_back({std::move(name), readme().where(number)});
	}

	return mentions;
}

// ---------------------------------------------------------------------------
// The project's real sets
// ---------------------------------------------------------------------------

// build.sh's modes: its mode_<name> functions, a "-" in the mode being "_" in the function name
// (main()'s dispatch rule). Mode -> where it is defined.
std::map<std::string, std::string> buildShModes() {
	const fs::path script = SOURCE_DIR / "build.sh";
	const std::vector<std::string> lines = readLines(script);
	const std::regex definition(R"(^mode_([a-z0-9_]+)\s*\(\)\s*\{)");
	std::map<std::string, std::string> modes;

	for(std::size_t i = 0; i < lines.size(); i++) {
		std::smatch match;

		if(!std::regex_search(lines[i], match, definition)) continue;

		std::string mode = match[1].str();

		for(char& c : mode) {
			if(c == '_') c = '-';
		}

		modes[mode] = place(script, i + 1);
	}

	return modes;
}

struct CMakeOption {
	std::string defaultValue; // ON or OFF
	std::string where;
};

// Every CMakeLists.txt of the source tree; build trees (a CMakeCache.txt: build/, build-asan/,
// ...) and hidden directories hold none of the project's own.
std::vector<fs::path> cmakeListsFiles() {
	std::vector<fs::path> files;

	for(auto it = fs::recursive_directory_iterator(SOURCE_DIR); it != fs::recursive_directory_iterator(); ++it) {
		if(it->is_directory()) {
			if(it->path().filename().string().starts_with('.') || fs::exists(it->path() / "CMakeCache.txt"))
				it.disable_recursion_pending();
		} else if(it->path().filename() == "CMakeLists.txt") files.push_back(it->path());
	}

	return files;
}

// The arguments of the command call that starts at text[open] ('('), to its ')': quoted
// arguments (whose descriptions may hold parentheses) unquoted.
std::vector<std::string> callArguments(const std::string& text, std::size_t open) {
	std::vector<std::string> arguments;
	std::size_t i = open + 1;

	while(i < text.size() && text[i] != ')') {
		if(std::isspace(static_cast<unsigned char>(text[i]))) {
			i++;
		} else if(text[i] == '"') {
			std::string argument;

			for(i++; i < text.size() && text[i] != '"'; i++) {
				if(text[i] == '\\' && i + 1 < text.size()) i++;

				argument += text[i];
			}

			arguments.push_back(argument);
			i++;
		} else {
			const std::size_t end = text.find_first_of(" \t\r\n)", i);
			arguments.push_back(text.substr(i, end - i));
			i = end;
		}
	}

	return arguments;
}

// Every option(<name> "<help>" [value]) of the CMakeLists.txt files; the value defaults to OFF as
// in CMake.
std::map<std::string, CMakeOption> cmakeOptions() {
	const std::regex call(R"(^\s*option\s*\()", std::regex::icase);
	std::map<std::string, CMakeOption> options;

	for(const fs::path& file : cmakeListsFiles()) {
		const std::vector<std::string> lines = readLines(file);
		std::string text;
		std::vector<std::size_t> lineStart;

		for(const std::string& line : lines) {
			lineStart.push_back(text.size());
			text += line + "\n";
		}

		for(std::size_t i = 0; i < lines.size(); i++) {
			std::smatch match;

			if(!std::regex_search(lines[i], match, call)) continue;

			const std::size_t open = lineStart[i] + static_cast<std::size_t>(match.length(0)) - 1;
			const std::vector<std::string> arguments = callArguments(text, open);

			if(arguments.empty()) {
				ADD_FAILURE() << place(file, i + 1) << ": an option() without a name";
				continue;
			}

			options[arguments[0]] = {arguments.size() > 2 ? arguments[2] : "OFF", place(file, i + 1)};
		}
	}

	return options;
}

// The CLI as it describes itself: its commands from the "commands:" list of `slughorn --help`,
// each with the options its `slughorn <command> --help` names, and the options the usage itself
// names (--help).
struct Cli {
	std::set<std::string> usageOptions;
	std::map<std::string, std::set<std::string>> commands;

	std::set<std::string> allOptions() const {
		std::set<std::string> all = usageOptions;

		for(const auto& [command, options] : commands) all.insert(options.begin(), options.end());

		return all;
	}
};

#ifdef SLUGHORN_CLI_PATH
std::set<std::string> optionsIn(const std::string& help) {
	const std::vector<std::string> found = captures(help, LONG_OPTION);

	return {found.begin(), found.end()};
}

Cli loadCli() {
	const RunResult usage = runCli("--help");

	if(usage.exitCode != 0) throw std::runtime_error("slughorn --help exited with " + std::to_string(usage.exitCode) + ":\n" + usage.output);

	Cli cli;
	cli.usageOptions = optionsIn(usage.output);
	std::istringstream lines(usage.output);
	const std::regex entry(R"(^  ([a-z][a-z0-9-]*)\s)");
	bool inList = false;

	for(std::string line; std::getline(lines, line);) {
		std::smatch match;

		if(line == "commands:") inList = true;
		else if(inList && std::regex_search(line, match, entry)) cli.commands[match[1].str()] = {};
		else inList = false;
	}

	for(auto& [command, options] : cli.commands) {
		const RunResult help = runCli(command + " --help");

		if(help.exitCode != 0)
			throw std::runtime_error("slughorn " + command + " --help exited with " + std::to_string(help.exitCode) + ":\n" + help.output);

		options = optionsIn(help.output);
	}

	return cli;
}
#endif

// The built CLI, or nothing where it is not built.
const Cli* builtCli() {
#ifdef SLUGHORN_CLI_PATH
	static const Cli cli = loadCli();

	return &cli;
#else
	return nullptr;
#endif
}

// osgdb_slug's options as the loaded plugin's supportedOptions() names them ("size=<units>" is
// size), or nothing where the plugin is not built. Option -> its supportedOptions() entry.
std::optional<std::map<std::string, std::string>> pluginOptions() {
#ifdef OSGDB_SLUG_LIBRARY_PATH
	// The built plugin, ahead of any installed one on OSG_LIBRARY_PATH.
	osgDB::Registry::instance()->getLibraryFilePathList().push_front(OSGDB_SLUG_LIBRARY_PATH);
	const osgDB::ReaderWriter* plugin = osgDB::Registry::instance()->getReaderWriterForExtension("slugb");

	if(!plugin) throw std::runtime_error("osgDB found no plugin for .slugb under " OSGDB_SLUG_LIBRARY_PATH);

	std::map<std::string, std::string> options;

	for(const auto& [entry, description] : plugin->supportedOptions()) options[entry.substr(0, entry.find('='))] = entry;

	return options;
#else
	return std::nullopt;
#endif
}

} // namespace

TEST(Readme, NamesOnlyBuildShModesThatExist) {
	const std::map<std::string, std::string> modes = buildShModes();
	// build, demo, gallery, test, stress, bench, sanitize, fuzz, ci-sanitize, deps, clean at the time of writing.
	ASSERT_GE(modes.size(), 8u) << "build.sh's mode_<name> functions were not found: " << keys(modes);

	const std::vector<Mention> named = codeMentions(std::regex(R"(\./build\.sh\s+([a-z][a-z0-9-]*))"));
	ASSERT_GE(named.size(), modes.size()) << "the README's `./build.sh <mode>` mentions were not found";

	for(const Mention& mention : named) {
		EXPECT_TRUE(modes.contains(mention.name))
			<< mention.where << " names `./build.sh " << mention.name << "`, but build.sh has no such mode (no mode_"
			<< std::regex_replace(mention.name, std::regex("-"), "_") << " function); its modes: " << keys(modes);
	}
}

// The table of "## build.sh modes" (rows "| `./build.sh <mode> ...` | what it does |") has a row
// for every mode.
TEST(Readme, BuildShModesTableListsEveryMode) {
	const auto section = readme().section("build.sh modes");
	ASSERT_TRUE(section) << "README.md has no \"## build.sh modes\" section";

	std::set<std::string> rows;

	for(const Mention& row : lineMentions(std::regex(R"(^\|\s*`\./build\.sh\s+([a-z][a-z0-9-]*))"), section->first, section->second)) rows.insert(row.name);

	for(const auto& [mode, where] : buildShModes()) {
		EXPECT_TRUE(rows.contains(mode)) << where << ": build.sh's mode " << mode << " has no row in README.md's \"## build.sh modes\" table";
	}
}

// The options table of "## Building by hand" (rows "| `NAME` | ON/OFF | meaning |") against every
// option() both ways, defaults included; -DNAME=... in the README's code must be an option too.
TEST(Readme, CMakeOptionsTableMatchesTheOptions) {
	const std::map<std::string, CMakeOption> options = cmakeOptions();
	ASSERT_GE(options.size(), 5u) << "no option() calls found in the CMakeLists.txt files: " << keys(options);

	const std::vector<Mention> names = lineMentions(std::regex(R"(^\|\s*`([A-Z][A-Z0-9_]*)`\s*\|\s*(?:ON|OFF)\s*\|)"));
	const std::vector<Mention> defaults = lineMentions(std::regex(R"(^\|\s*`[A-Z][A-Z0-9_]*`\s*\|\s*(ON|OFF)\s*\|)"));
	ASSERT_GE(names.size(), 5u) << "README.md has no CMake options table (rows \"| `NAME` | ON or OFF | meaning |\")";
	ASSERT_EQ(names.size(), defaults.size());

	std::set<std::string> listed;

	for(std::size_t i = 0; i < names.size(); i++) {
		const Mention& row = names[i];
		listed.insert(row.name);
		const auto option = options.find(row.name);

		if(option == options.end()) {
			ADD_FAILURE() << row.where << " lists the CMake option " << row.name << ", which no CMakeLists.txt declares with option(); options: "
						  << keys(options);
		} else {
			EXPECT_EQ(defaults[i].name, option->second.defaultValue)
				<< row.where << " gives " << row.name << " the default " << defaults[i].name << ", " << option->second.where << " "
				<< option->second.defaultValue;
		}
	}

	for(const auto& [name, option] : options) {
		EXPECT_TRUE(listed.contains(name)) << option.where << ": option(" << name << ") is missing from README.md's CMake options table (from "
										   << names.front().where << ")";
	}

	// CMAKE_* (CMAKE_BUILD_TYPE, CMAKE_PREFIX_PATH) are CMake's own variables, not options here.
	for(const Mention& mention : codeMentions(std::regex(R"(-D([A-Z][A-Z0-9_]*)=)"))) {
		if(mention.name.starts_with("CMAKE_")) continue;

		EXPECT_TRUE(options.contains(mention.name))
			<< mention.where << " passes -D" << mention.name << ", which no CMakeLists.txt declares with option()";
	}
}

// A command is named as `slughorn <command>` at the start of a code span or code line, or after
// "bin/" (build/bin/slughorn render ...).
const std::regex CLI_COMMAND(R"((?:^\s*|bin/)slughorn\s+([a-z][a-z0-9-]*))");

TEST(Readme, CliCommandsMatchTheCli) {
	const Cli* cli = builtCli();

	if(!cli) GTEST_SKIP() << "the slughorn CLI is not built (SLUGHORN_BUILD_TOOLS, FreeType, HarfBuzz and Cairo are needed)";

	// info, list, render, text, sheet, svg, font, convert at the time of writing.
	ASSERT_GE(cli->commands.size(), 4u) << "slughorn --help listed too few commands: " << keys(cli->commands);

	const std::vector<Mention> named = codeMentions(CLI_COMMAND);
	std::set<std::string> mentioned;

	for(const Mention& mention : named) {
		mentioned.insert(mention.name);
		EXPECT_TRUE(cli->commands.contains(mention.name))
			<< mention.where << " names `slughorn " << mention.name << "`, which is no command of the CLI; slughorn --help lists "
			<< keys(cli->commands);
	}

	for(const auto& [command, options] : cli->commands) {
		EXPECT_TRUE(mentioned.contains(command))
			<< "the CLI's command " << command << " (slughorn --help) is not in README.md: name it as `slughorn " << command
			<< " ...` in \"## The CLI\"";
	}
}

// Options on a code line that names a command must be that command's (or the usage's); the other
// options in "## The CLI" must be some command's.
TEST(Readme, NamesOnlyCliOptionsThatExist) {
	const Cli* cli = builtCli();

	if(!cli) GTEST_SKIP() << "the slughorn CLI is not built (SLUGHORN_BUILD_TOOLS, FreeType, HarfBuzz and Cairo are needed)";

	const std::set<std::string> all = cli->allOptions();
	ASSERT_GE(all.size(), 10u) << "the CLI's --help texts named too few options: " << join(all);

	const auto section = readme().section("The CLI");
	ASSERT_TRUE(section) << "README.md has no \"## The CLI\" section";

	std::size_t checked = 0;

	for(const Code& code : readme().code) {
		std::smatch command;
		const bool namesCommand = std::regex_search(code.text, command, CLI_COMMAND) && cli->commands.contains(command[1].str());

		if(!namesCommand && (code.line < section->first || code.line >= section->second)) continue;

		std::set<std::string> valid = all;
		std::string source = "no `slughorn <command> --help` lists";

		if(namesCommand) {
			valid = cli->usageOptions;
			valid.insert(cli->commands.at(command[1].str()).begin(), cli->commands.at(command[1].str()).end());
			source = "`slughorn " + command[1].str() + " --help` does not list";
		}

		for(const std::string& option : captures(code.text, LONG_OPTION)) {
			checked++;
			EXPECT_TRUE(valid.contains(option)) << readme().where(code.line) << " names " << option << ", which " << source;
		}
	}

	EXPECT_GE(checked, 5u) << "too few CLI options found in README.md's \"## The CLI\" to have checked anything";
}

// The options table of the plugin's section (rows "| `name=...` | meaning |") and every -O '...'
// option string in the README's code name only options the plugin has, and the table has a row
// for each of them.
TEST(Readme, PluginOptionsTableMatchesThePlugin) {
	const std::optional<std::map<std::string, std::string>> options = pluginOptions();

	if(!options) GTEST_SKIP() << "the osgdb_slug plugin is not built (SLUGHORN_BUILD_OSGSLUG=OFF)";

	// composite, text, path, grid, size, format at the time of writing.
	ASSERT_GE(options->size(), 4u) << "the plugin's supportedOptions() named too few options: " << keys(*options);

	const auto section = readme().section("The osgDB plugin");
	ASSERT_TRUE(section) << "README.md has no \"## The osgDB plugin\" section";

	const std::vector<Mention> rows = lineMentions(std::regex(R"(^\|\s*`([a-z][a-z0-9_-]*)=)"), section->first, section->second);
	ASSERT_GE(rows.size(), 4u) << "README.md's plugin section has no options table (rows \"| `name=...` | meaning |\")";

	std::vector<Mention> named = rows;

	for(const Mention& given : codeMentions(std::regex(R"(-O\s+'([^']*)')"))) {
		for(std::string& name : captures(given.name, std::regex(R"((?:^|\s)([a-z][a-z0-9_-]*)=)"))) named.push_back({std::move(name), given.where});
	}

	for(const Mention& mention : named) {
		EXPECT_TRUE(options->contains(mention.name))
			<< mention.where << " names the plugin option " << mention.name << "=, which osgdb_slug's supportedOptions() does not list; it lists "
			<< keys(*options);
	}

	for(const auto& option : *options) {
		EXPECT_TRUE(std::any_of(rows.begin(), rows.end(), [&](const Mention& row) { return row.name == option.first; }))
			<< "osgdb_slug's supportedOptions() lists " << option.second << ", which README.md's plugin options table has no row for";
	}
}

// The programs of examples/ (each .cpp there with a main()): name -> source text.
std::map<std::string, std::string> examplePrograms() {
	std::map<std::string, std::string> programs;

	for(const fs::directory_entry& entry : fs::directory_iterator(SOURCE_DIR / "examples")) {
		if(entry.path().extension() != ".cpp") continue;

		std::ostringstream text;

		text << std::ifstream(entry.path()).rdbuf();

		if(text.str().find("int main(") != std::string::npos) programs[entry.path().stem().string()] = text.str();
	}

	return programs;
}

// `./build.sh gallery` runs every demo: its GALLERY_DEMOS list names each program of examples/
// once, and no other; the README opens with the gallery's committed picture, a small PNG.
TEST(Readme, GalleryRunsEveryDemoAndTheReadmeShowsIt) {
	const fs::path script = SOURCE_DIR / "build.sh";
	const std::vector<std::string> lines = readLines(script);
	const std::map<std::string, std::string> programs = examplePrograms();
	std::map<std::string, std::string> listed; // program -> where
	bool inList = false;

	for(std::size_t i = 0; i < lines.size(); i++) {
		std::smatch entry;

		if(lines[i].starts_with("GALLERY_DEMOS=(")) inList = true;
		else if(inList && lines[i] == ")") inList = false;
		else if(inList && std::regex_search(lines[i], entry, std::regex(R"(^\s*"([a-z][a-z0-9-]*)\s)"))) {
			EXPECT_FALSE(listed.contains(entry[1])) << place(script, i + 1) << ": " << entry[1] << " is in GALLERY_DEMOS twice";
			listed[entry[1]] = place(script, i + 1);
		}
	}

	ASSERT_GE(listed.size(), 4u) << "build.sh has no GALLERY_DEMOS=( ... ) list";

	for(const auto& [program, where] : listed)
		EXPECT_TRUE(programs.contains(program)) << where << ": GALLERY_DEMOS runs " << program << ", which is no program in examples/";

	for(const auto& program : programs)
		EXPECT_TRUE(listed.contains(program.first)) << "examples/" << program.first << ".cpp is not in build.sh's GALLERY_DEMOS (the gallery)";

	std::smatch image;
	const std::string first = readme().lines.size() > 2 ? readme().lines[2] : "";

	ASSERT_TRUE(std::regex_match(first, image, std::regex(R"(!\[[^\]]+\]\(([^)]+\.png)\))")))
		<< "README.md's third line is not the gallery's image (![...](docs/gallery.png)): " << first;

	const fs::path picture = SOURCE_DIR / image[1].str();

	ASSERT_TRUE(fs::exists(picture)) << "README.md:3 shows " << image[1] << ", which does not exist";
	EXPECT_LT(fs::file_size(picture), 300u * 1024u) << image[1] << " is too large for the repository";
}

// The demos table of "## Demos" (rows "| `name` | what it shows | command |") against the
// programs of examples/ (each .cpp with a main()) both ways; each option a row's command passes
// is one that program's source names.
TEST(Readme, DemosTableMatchesTheExamples) {
	std::map<std::string, std::string> programs = examplePrograms();

	ASSERT_GE(programs.size(), 4u) << "examples/ has too few programs: " << keys(programs);

	const auto section = readme().section("Demos");
	ASSERT_TRUE(section) << "README.md has no \"## Demos\" section";

	const std::regex row(R"(^\|\s*`([a-z][a-z0-9-]*)`\s*\|.*\|\s*(`[^|]*`)\s*\|\s*$)");
	std::set<std::string> listed;

	for(std::size_t number = section->first; number < section->second; number++) {
		const std::string& line = readme().lines[number - 1];
		std::smatch match;

		if(!std::regex_match(line, match, row)) continue;

		const std::string name = match[1];

		listed.insert(name);

		if(!programs.contains(name)) {
			ADD_FAILURE() << readme().where(number) << " lists the demo " << name << ", which is no program in examples/ (" << keys(programs) << ")";
			continue;
		}

		for(const std::string& option : captures(match[2], LONG_OPTION)) {
			EXPECT_NE(programs[name].find(option), std::string::npos) << readme().where(number) << " runs " << name << " with " << option << ", which examples/" << name << ".cpp does not name";
		}
	}

	for(const auto& program : programs) {
		EXPECT_TRUE(listed.contains(program.first)) << "examples/" << program.first << ".cpp is not in README.md's demos table (\"## Demos\")";
	}
}
