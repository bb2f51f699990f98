#pragma once

// The machine a bench ran on, as its header line prints it: CPU model, hardware threads and the
// load average at the start (other work on the machine makes timings noisy).

#include <cstdio>
#include <cstring>
#include <string>
#include <thread>

namespace slughorn::bench {

inline std::string describeMachine() {
	std::string model = "unknown CPU";

	if(std::FILE* f = std::fopen("/proc/cpuinfo", "r")) {
		char line[512];

		while(std::fgets(line, sizeof line, f)) {
			if(std::strncmp(line, "model name", 10) != 0) continue;

			const char* colon = std::strchr(line, ':');

			if(colon) {
				model = colon + 1 + std::strspn(colon + 1, " \t");
				model.erase(model.find_last_not_of(" \n") + 1);
			}

			break;
		}

		std::fclose(f);
	}

	double load[3] = {-1, -1, -1};

	if(std::FILE* f = std::fopen("/proc/loadavg", "r")) {
		if(std::fscanf(f, "%lf %lf %lf", &load[0], &load[1], &load[2]) != 3) load[0] = load[1] = load[2] = -1;

		std::fclose(f);
	}

	char text[640];

	std::snprintf(text, sizeof text, "%s, %u hardware threads, load average %.2f %.2f %.2f", model.c_str(), std::thread::hardware_concurrency(), load[0],
		load[1], load[2]);

	return text;
}

} // namespace slughorn::bench
