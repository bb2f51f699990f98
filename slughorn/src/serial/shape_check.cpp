#include "serial/shape_check.hpp"

#include "slughorn/serial.hpp"

namespace slughorn::serial::detail {

void checkShape(const Shape& s, std::size_t index, const std::string& source) {
	for(const auto& [splits, field] : {std::pair{&s.splitsX, "splits_x"}, std::pair{&s.splitsY, "splits_y"}}) {
		for(std::size_t i = 0; i < splits->size(); i++) {
			const slug_t split = (*splits)[i];

			if(!(split > 0 && split < 1))
				throw ReadError(source, "shapes[" + std::to_string(index) + "]." + field + "[" + std::to_string(i) + "]",
					"is " + std::to_string(split) + ", outside (0, 1)");
		}
	}
}

} // namespace slughorn::serial::detail
