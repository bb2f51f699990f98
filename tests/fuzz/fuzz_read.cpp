// libFuzzer harness for slughorn::serial::read (the .slug, .slugb and slughorn 1.x readers).
// Aborts when an accepted atlas is not built, or has a shape that render::decode() refuses (what
// a reader accepts, the renderers must be able to draw). Build and run: ./build.sh fuzz
// [seconds]; seeds in tests/fuzz/corpus (see README there).

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <span>

#include <slughorn/render.hpp>
#include <slughorn/serial.hpp>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
	try {
		const slughorn::Atlas atlas = slughorn::serial::read(std::span<const uint8_t>(data, size), "fuzz input", {});

		// What a reader accepts is built and consistent.
		if(!atlas.is_built()) std::abort();

		for(const slughorn::Shape& shape : atlas.shapes()) slughorn::render::decode(atlas, shape.key);
	} catch(const slughorn::serial::ReadError& error) {
		if(error.what()[0] == '\0') std::abort();
	}

	return 0;
}
