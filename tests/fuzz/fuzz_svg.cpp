// libFuzzer harness for slughorn::svg::importSvg (SVG files come from users and the web): any
// bytes must import, or fail with std::runtime_error (malformed XML, no <svg> root, an empty
// viewport) carrying a message, and what imported must build. Any other exception, a crash, a
// hang or unbounded memory is a finding. Build and run: ./build.sh fuzz [seconds].

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string_view>

#include <slughorn/svg.hpp>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
	slughorn::Atlas atlas;
	const std::string_view text(reinterpret_cast<const char*>(data), size);

	try {
		const slughorn::svg::ImportResult result = slughorn::svg::importSvg(atlas, text, "fuzz.svg", "fuzz");

		// Every warning names the file.
		for(const std::string& w : result.warnings) {
			if(w.rfind("fuzz.svg:", 0) != 0) std::abort();
		}
	} catch(const std::runtime_error& error) {
		if(std::string_view(error.what()).rfind("fuzz.svg", 0) != 0) std::abort();

		return 0;
	}

	atlas.build();

	return 0;
}
