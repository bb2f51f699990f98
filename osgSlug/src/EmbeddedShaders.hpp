#pragma once

#include <string>
#include <vector>

namespace osgSlug::embedded {

// One shader file compiled into the library.
struct Shader {
	const char* name;
	const char* source;
};

// Every file of shaders/, generated at build time.
const std::vector<Shader>& shaders();

} // namespace osgSlug::embedded
