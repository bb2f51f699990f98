#pragma once

// Runs the built slughorn CLI (SLUGHORN_CLI_PATH, the slughorn_cli target's file) for the tests
// that check what it does and what it says about itself.

#include <sys/wait.h>

#include <cstddef>
#include <cstdio>
#include <string>

struct RunResult {
	int exitCode = -1;
	std::string output; // stdout and stderr together
};

// Runs the CLI with `arguments` (already shell-quoted where needed).
inline RunResult runCli(const std::string& arguments) {
	const std::string command = std::string("'") + SLUGHORN_CLI_PATH + "' " + arguments + " 2>&1";
	RunResult result;
	FILE* pipe = popen(command.c_str(), "r");

	if(!pipe) return result;

	char buffer[512];

	while(const std::size_t n = fread(buffer, 1, sizeof(buffer), pipe)) result.output.append(buffer, n);

	const int status = pclose(pipe);

	result.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;

	return result;
}
