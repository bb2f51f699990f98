#include "list_command.hpp"

#include <iostream>

#include "arguments.hpp"
#include "slughorn/serial.hpp"
#include "usage_error.hpp"

namespace slughorn::cli {

int runList(const std::vector<std::string>& args) {
	bool shapes = true;
	bool composites = true;
	std::vector<std::string> positional;

	for(const std::string& arg : args) {
		if(arg == "--shapes") composites = false;
		else if(arg == "--composites") shapes = false;
		else if(isOption(arg)) rejectOption(arg);
		else positional.push_back(arg);
	}

	if(!shapes && !composites) throw UsageError("--shapes and --composites exclude each other");

	expectPositional(positional, 1, 1, "<atlas>");

	const Atlas atlas = serial::read(positional[0]);
	const bool prefix = shapes && composites;

	if(shapes)
		for(const Shape& shape : atlas.shapes()) std::cout << (prefix ? "shape " : "") << shape.key.str() << "\n";

	if(composites)
		for(const Key& key : atlas.compositeKeys()) std::cout << (prefix ? "composite " : "") << key.str() << "\n";

	return 0;
}

} // namespace slughorn::cli
