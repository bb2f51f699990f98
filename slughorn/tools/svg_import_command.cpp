#include "svg_import_command.hpp"

#include <iostream>

#include "arguments.hpp"
#include "atlas_source.hpp"
#include "slughorn/serial.hpp"
#include "slughorn/svg.hpp"
#include "usage_error.hpp"

namespace slughorn::cli {

int runSvgImport(const std::vector<std::string>& args) {
	for(const std::string& arg : args)
		if(isOption(arg)) rejectOption(arg);

	expectPositional(args, 2, args.size() < 2 ? 2 : args.size(), "<icon.svg> [more.svg ...] <out.slug|out.slugb>");

	const std::string& output = args.back();

	if(!isAtlasPath(output)) throw UsageError("the output '" + output + "' must end in .slug or .slugb");

	Atlas atlas;

	for(std::size_t i = 0; i + 1 < args.size(); i++) {
		const svg::ImportResult result = svg::importSvgFile(atlas, args[i]);

		for(const std::string& warning : result.warnings) std::cerr << "slughorn svg-import: warning: " << warning << "\n";

		std::cout << args[i] << ": composite '" << result.key.str() << "' (" << result.width << " x " << result.height
				  << ", em box 0 0 1 " << result.height / result.width << "), " << atlas.getComposite(result.key)->size()
				  << " layers, " << result.elementKeys.size() << " element keys\n";
	}

	atlas.build();
	serial::write(atlas, output);
	std::cout << output << ": " << atlas.shapes().size() << " shapes, " << atlas.compositeKeys().size() << " composites, "
			  << atlas.gradients().size() << " gradients\n";

	return 0;
}

} // namespace slughorn::cli
