#include "key_argument.hpp"

#include <stdexcept>

#include "slughorn/key_text.hpp"
#include "usage_error.hpp"

namespace slughorn::cli {

Key parseKeyArgument(std::string_view argument) {
	try {
		return parseKeyText(argument);
	} catch(const std::invalid_argument& error) {
		throw UsageError(error.what());
	}
}

} // namespace slughorn::cli
