#include "convert_command.hpp"

#include <iostream>

#include "arguments.hpp"
#include "atlas_source.hpp"
#include "slughorn/serial.hpp"
#include "usage_error.hpp"

namespace slughorn::cli {

int runConvert(const std::vector<std::string>& args) {
	for(const std::string& arg : args)
		if(isOption(arg)) rejectOption(arg);

	expectPositional(args, 2, 2, "<in> <out.slug|out.slugb>");

	if(!isAtlasPath(args[1])) throw UsageError("the output '" + args[1] + "' must end in .slug or .slugb");

	const Atlas atlas = serial::read(args[0]);

	serial::write(atlas, args[1]);
	std::cout << args[1] << ": " << atlas.shapes().size() << " shapes, " << atlas.compositeKeys().size() << " composites, "
			  << atlas.gradients().size() << " gradients\n";

	return 0;
}

} // namespace slughorn::cli
