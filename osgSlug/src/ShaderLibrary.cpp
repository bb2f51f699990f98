#include "ShaderLibrary.hpp"

#include <cstdlib>
#include <fstream>
#include <mutex>
#include <sstream>
#include <stdexcept>

#include <osg/Shader>

#include "ContextPath.hpp"
#include "EmbeddedShaders.hpp"

namespace osgSlug::shaders {

namespace {

// The #defines that select a variant (ShaderFeatures.hpp): a drawable's features, the
// per-StateSet modes, and the atlas' texture width.
const char* const FEATURE_DEFINES =
	"#pragma import_defines(OSGSLUG_GRADIENTS, OSGSLUG_SPREAD, OSGSLUG_FOCAL, OSGSLUG_EVEN_ODD, OSGSLUG_OVERLAPS, OSGSLUG_CELLS, OSGSLUG_INDIRECT, OSGSLUG_EFFECTS, "
	"OSGSLUG_SUBDIVIDED, OSGSLUG_COLOR_GRADIENT, OSGSLUG_DEBUG, OSGSLUG_LAYER_MASK, OSGSLUG_TEXT, OSGSLUG_EXACT, OSGSLUG_FOOTPRINT, OSGSLUG_WIDTH_SHIFT)\n";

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

// The program of a drawable path. The SSBO program, on a context without storage buffers,
// applies the GL3 program instead (drawPathOn() decides, as it does for the drawables' data).
// Applying the chosen program is what a Program attribute does (it makes that program the one
// uniforms go to), so OSG's state tracking and uniforms work unchanged; to anything that inspects
// it, it is the SSBO program. Its own class also tells scene files (osgdb_serializers_osgslug) that
// it is the library's program, which they do not hold: a drawable read back compiles with the
// library's program of that time.
class PathProgram: public osg::Program {
public:
	PathProgram() = default;
	explicit PathProgram(osg::Program* fallback): _fallback(fallback) {}
	PathProgram(const PathProgram& other, const osg::CopyOp& copyop): osg::Program(other, copyop), _fallback(other._fallback) {}

	META_StateAttribute(osgSlug, PathProgram, PROGRAM)

	int compare(const osg::StateAttribute& sa) const override {
		if(const int programs = osg::Program::compare(sa)) return programs;

		COMPARE_StateAttribute_Types(PathProgram, sa)
		COMPARE_StateAttribute_Parameter(_fallback)

		return 0;
	}

	void apply(osg::State& state) const override {
		if(useFallback(state)) _fallback->apply(state);
		else osg::Program::apply(state);
	}

	void compileGLObjects(osg::State& state) const override {
		if(useFallback(state)) _fallback->compileGLObjects(state);
		else osg::Program::compileGLObjects(state);
	}

	void resizeGLObjectBuffers(unsigned int maxSize) override {
		osg::Program::resizeGLObjectBuffers(maxSize);

		if(_fallback) _fallback->resizeGLObjectBuffers(maxSize);
	}

	void releaseGLObjects(osg::State* state) const override {
		osg::Program::releaseGLObjects(state);

		if(_fallback) _fallback->releaseGLObjects(state);
	}

private:
	// A default-constructed one (OSG clones one as the global default) is a plain, empty Program.
	bool useFallback(const osg::State& state) const {
		return _fallback && drawPathOn(state, ShapeDrawable::SSBO) == ShapeDrawable::GL3;
	}

	osg::ref_ptr<osg::Program> _fallback;
};

std::mutex programsMutex;
osg::ref_ptr<osg::Program> programs[2];

// Index = ShapeDrawable::DrawPath; the caller holds programsMutex.
osg::Program* linked(ShapeDrawable::DrawPath path) {
	osg::ref_ptr<osg::Program>& slot = programs[path];

	if(!slot) {
		const bool ssbo = path == ShapeDrawable::SSBO;
		const char* version = ssbo ? "430" : "330";

		slot = ssbo ? new PathProgram(linked(ShapeDrawable::GL3)) : new PathProgram;
		slot->setName(ssbo ? "osgSlug SSBO path" : "osgSlug GL3 path");
		slot->addShader(new osg::Shader(osg::Shader::VERTEX, assemble(version, {"slug_vertex.glsl", ssbo ? "slug_ssbo.vert.glsl" : "slug_gl3.vert.glsl"})));
		slot->addShader(new osg::Shader(osg::Shader::FRAGMENT, assemble(version, {"slug_coverage.glsl", "slug_exact_area.glsl", "slug_fragment.glsl"})));
	}

	return slot.get();
}

} // namespace

osg::Program* program(ShapeDrawable::DrawPath path) {
	std::lock_guard<std::mutex> lock(programsMutex);

	return linked(path);
}

void releaseGLObjects(osg::State* state) {
	std::lock_guard<std::mutex> lock(programsMutex);

	for(const osg::ref_ptr<osg::Program>& p : programs) {
		if(p) p->releaseGLObjects(state);
	}
}

} // namespace osgSlug::shaders
