#include "ShaderLibrary.hpp"

#include <cstdlib>
#include <fstream>
#include <mutex>
#include <sstream>
#include <stdexcept>

#include <osg/Shader>

#include "EmbeddedShaders.hpp"

namespace osgSlug::shaders {

namespace {

// The #defines that select a variant (ShaderFeatures.hpp): a drawable's features, the
// per-StateSet modes, and the atlas' texture width.
const char* const FEATURE_DEFINES =
	"#pragma import_defines(OSGSLUG_GRADIENTS, OSGSLUG_EVEN_ODD, OSGSLUG_OVERLAPS, OSGSLUG_CELLS, OSGSLUG_INDIRECT, OSGSLUG_EFFECTS, "
	"OSGSLUG_SUBDIVIDED, OSGSLUG_DEBUG, OSGSLUG_LAYER_MASK, OSGSLUG_TEXT, OSGSLUG_FOOTPRINT, OSGSLUG_WIDTH_SHIFT)\n";

std::string assemble(const char* version, std::initializer_list<const char*> files) {
	std::string text = std::string("#version ") + version + "\n" + FEATURE_DEFINES;

	for(const char* file : files) text += "// ---- " + std::string(file) + "\n" + source(file);

	return text;
}

} // namespace

std::string source(const std::string& name) {
	if(const char* dir = std::getenv("OSGSLUG_SHADER_PATH"); dir && *dir) {
		std::ifstream file(std::string(dir) + "/" + name);

		if(file) {
			std::ostringstream text;

			text << file.rdbuf();

			return text.str();
		}
	}

	for(const embedded::Shader& shader : embedded::shaders()) {
		if(name == shader.name) return shader.source;
	}

	throw std::runtime_error("osgSlug: no shader file '" + name + "' (embedded or in OSGSLUG_SHADER_PATH)");
}

namespace {

std::mutex programsMutex;
osg::ref_ptr<osg::Program> programs[2];

} // namespace

osg::Program* program(Path path) {
	std::lock_guard<std::mutex> lock(programsMutex);
	osg::ref_ptr<osg::Program>& slot = programs[path == Path::SSBO ? 0 : 1];

	if(!slot) {
		const bool ssbo = path == Path::SSBO;
		const char* version = ssbo ? "430" : "330";

		slot = new osg::Program;
		slot->setName(ssbo ? "osgSlug SSBO path" : "osgSlug GL3 path");
		slot->addShader(new osg::Shader(osg::Shader::VERTEX, assemble(version, {"slug_vertex.glsl", ssbo ? "slug_ssbo.vert.glsl" : "slug_gl3.vert.glsl"})));
		slot->addShader(new osg::Shader(osg::Shader::FRAGMENT, assemble(version, {"slug_coverage.glsl", "slug_fragment.glsl"})));
	}

	return slot.get();
}

void releaseGLObjects(osg::State* state) {
	std::lock_guard<std::mutex> lock(programsMutex);

	for(const osg::ref_ptr<osg::Program>& p : programs) {
		if(p) p->releaseGLObjects(state);
	}
}

} // namespace osgSlug::shaders
