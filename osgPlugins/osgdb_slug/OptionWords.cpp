#include "OptionWords.hpp"

#include <stdexcept>

namespace osgSlugPlugin {

namespace {

// What a backslash before `next` stands for; '\0' when it is an ordinary backslash.
char escaped(char next) {
	switch(next) {
	case '"':
	case '\'':
	case '\\': return next;
	case 'n': return '\n';
	default: return '\0';
	}
}

} // namespace

std::vector<std::string> splitOptionWords(std::string_view options) {
	std::vector<std::string> words;
	std::string word;
	bool inWord = false;
	// The quote that is open, or '\0'.
	char quote = '\0';

	for(std::size_t i = 0; i < options.size(); i++) {
		const char c = options[i];
		const char next = i + 1 < options.size() ? options[i + 1] : '\0';
		const std::string_view rest = options.substr(i);

		if(c == '\\' && escaped(next) != '\0') {
			word += escaped(next);
			i++;
		} else if(rest.starts_with("%20") || rest.starts_with("%25")) {
			word += rest[2] == '0' ? ' ' : '%';
			i += 2;
		} else if((c == '"' || c == '\'') && (quote == '\0' || quote == c)) {
			quote = quote == c ? '\0' : c;
		} else if(quote == '\0' && (c == ' ' || c == '\t')) {
			if(inWord) words.push_back(std::move(word));

			word.clear();
			inWord = false;

			continue;
		} else {
			word += c;
		}

		inWord = true;
	}

	if(quote == '"') throw std::invalid_argument("options '" + std::string(options) + "': a double quote is not closed");
	if(quote == '\'') throw std::invalid_argument("options '" + std::string(options) + "': a single quote is not closed (\\' is a literal one)");
	if(inWord) words.push_back(std::move(word));

	return words;
}

} // namespace osgSlugPlugin
