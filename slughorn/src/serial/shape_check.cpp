#include "serial/shape_check.hpp"

#include "slughorn/serial.hpp"

namespace slughorn::serial::detail {

void checkSplits(const std::vector<slug_t>& splits, std::size_t index, const char* field, const std::string& source) {
	for(std::size_t i = 0; i < splits.size(); i++) {
		const slug_t split = splits[i];

		if(!(split > 0 && split < 1))
			throw ReadError(source, "shapes[" + std::to_string(index) + "]." + field + "[" + std::to_string(i) + "]",
				"is " + std::to_string(split) + ", outside (0, 1)");
	}
}

} // namespace slughorn::serial::detail
