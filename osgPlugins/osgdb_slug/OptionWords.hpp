#pragma once

// The words of an osgDB option string. osgDB hands plugins the whole -O string, which osgviewer
// and osgconv take as one shell argument, so a value with spaces needs a quoting rule of its own:
//   text="Hello, world"   text='Hello, world'   text=Hello,%20world
// Words are separated by spaces or tabs. Double or single quotes keep spaces (and the other
// quote) inside a word and are removed; %20 is a space and %25 a percent sign (for URL-style
// strings with no quotes); \" \' \\ and \n are a double quote, a single quote, a backslash and a
// line break, inside quotes or not. Every other character stands for itself.

#include <string>
#include <string_view>
#include <vector>

namespace osgSlugPlugin {

// Throws std::invalid_argument naming the quote that is not closed.
std::vector<std::string> splitOptionWords(std::string_view options);

} // namespace osgSlugPlugin
