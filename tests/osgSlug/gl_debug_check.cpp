#include "gl_debug_check.hpp"

#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <stdexcept>
#include <string_view>

#include <gtest/gtest.h>
#include <osg/GL>
#include <osg/GLExtensions>

namespace osgSlug::test {

namespace {

std::mutex collectedMutex;
std::vector<GLDebugMessage> collected;

void GL_APIENTRY receive(GLenum source, GLenum type, GLuint id, GLenum severity, GLsizei length, const GLchar* text, const void*) {
	GLDebugMessage message{source, type, id, severity, length >= 0 ? std::string(text, std::size_t(length)) : std::string(text)};

	// Mesa ends some messages with a newline; the report puts one message a line.
	while(!message.text.empty() && (message.text.back() == '\n' || message.text.back() == '\r')) message.text.pop_back();

	std::lock_guard<std::mutex> lock(collectedMutex);

	collected.push_back(std::move(message));
}

const char* typeName(uint32_t type) {
	switch(type) {
	case GL_DEBUG_TYPE_ERROR: return "error";
	case GL_DEBUG_TYPE_DEPRECATED_BEHAVIOR: return "deprecated behaviour";
	case GL_DEBUG_TYPE_UNDEFINED_BEHAVIOR: return "undefined behaviour";
	case GL_DEBUG_TYPE_PORTABILITY: return "portability";
	case GL_DEBUG_TYPE_PERFORMANCE: return "performance";
	case GL_DEBUG_TYPE_MARKER: return "marker";
	case GL_DEBUG_TYPE_PUSH_GROUP: return "push group";
	case GL_DEBUG_TYPE_POP_GROUP: return "pop group";
	default: return "other";
	}
}

const char* sourceName(uint32_t source) {
	switch(source) {
	case GL_DEBUG_SOURCE_API: return "api";
	case GL_DEBUG_SOURCE_WINDOW_SYSTEM: return "window system";
	case GL_DEBUG_SOURCE_SHADER_COMPILER: return "shader compiler";
	case GL_DEBUG_SOURCE_THIRD_PARTY: return "third party";
	case GL_DEBUG_SOURCE_APPLICATION: return "application";
	default: return "other";
	}
}

const char* severityName(uint32_t severity) {
	switch(severity) {
	case GL_DEBUG_SEVERITY_HIGH: return "high";
	case GL_DEBUG_SEVERITY_MEDIUM: return "medium";
	case GL_DEBUG_SEVERITY_LOW: return "low";
	default: return "notification";
	}
}

// Runs the check after each test, before the result is printed (gtest calls OnTestEnd of the
// listeners in reverse order, the default printer's last).
class GLDebugListener: public testing::EmptyTestEventListener {
	void OnTestEnd(const testing::TestInfo&) override { checkGLDebugMessages(); }
};

[[maybe_unused]] const bool listenerInstalled = [] {
	testing::UnitTest::GetInstance()->listeners().Append(new GLDebugListener);

	return true;
}();

} // namespace

bool GLDebugMessage::isError() const {
	return type == GL_DEBUG_TYPE_ERROR || type == GL_DEBUG_TYPE_UNDEFINED_BEHAVIOR;
}

std::string GLDebugMessage::describe() const {
	return std::string(typeName(type)) + " (" + sourceName(source) + ", " + severityName(severity) + "): " + text;
}

GLDebugAllowlist GLDebugAllowlist::parse(std::istream& in, const std::string& name) {
	static constexpr std::string_view SEPARATOR = " -- ";
	GLDebugAllowlist allowlist;
	std::string line;

	for(int number = 1; std::getline(in, line); number++) {
		if(line.empty() || line[0] == '#') continue;

		const std::size_t separator = line.find(SEPARATOR);
		const std::string where = name + ":" + std::to_string(number);

		if(separator == std::string::npos || line.find_first_not_of(' ', separator + SEPARATOR.size()) == std::string::npos)
			throw std::runtime_error(where + ": an entry needs a reason: \"<message text> -- <why it is allowed>\"");
		if(separator == 0) throw std::runtime_error(where + ": an entry needs the text of the message it allows before \" -- \"");

		allowlist._texts.push_back(line.substr(0, separator));
	}

	return allowlist;
}

const GLDebugAllowlist& GLDebugAllowlist::committed() {
	static const auto read = []() -> std::pair<GLDebugAllowlist, std::string> {
		std::ifstream in(OSGSLUG_GL_DEBUG_ALLOWLIST);

		if(!in) return {{}, std::string("cannot read ") + OSGSLUG_GL_DEBUG_ALLOWLIST};

		try {
			return {parse(in, OSGSLUG_GL_DEBUG_ALLOWLIST), ""};
		} catch(const std::runtime_error& e) {
			return {{}, e.what()};
		}
	}();

	if(!read.second.empty()) throw std::runtime_error(read.second);

	return read.first;
}

namespace {

// Whether `text` contains `pattern`, each '*' of which matches any run of characters.
bool containsPattern(std::string_view text, std::string_view pattern) {
	std::size_t at = 0;

	while(!pattern.empty()) {
		const std::size_t star = pattern.find('*');
		const std::string_view piece = pattern.substr(0, star);
		const std::size_t found = text.find(piece, at);

		if(found == std::string_view::npos) return false;

		at = found + piece.size();
		pattern = star == std::string_view::npos ? std::string_view() : pattern.substr(star + 1);
	}

	return true;
}

} // namespace

bool GLDebugAllowlist::allows(const GLDebugMessage& message) const {
	for(const std::string& text : _texts) {
		if(containsPattern(message.text, text)) return true;
	}

	return false;
}

void collectGLDebugMessages(HeadlessRenderer& renderer) {
	collectGLDebugMessages(*renderer.context());
}

void collectGLDebugMessages(EGLGraphicsContext& context) {
	if(!context.debugContext()) throw std::runtime_error("collectGLDebugMessages: the context is not a debug context");

	if(!context.makeCurrent()) throw std::runtime_error("collectGLDebugMessages: cannot make the context current");

	// Through OSG's own function loading, as osgSlug reaches every GL call past 1.1.
	void(GL_APIENTRY * enable)(GLenum) = nullptr;
	PFNGLDEBUGMESSAGECONTROLPROC control = nullptr;
	PFNGLDEBUGMESSAGECALLBACKPROC callback = nullptr;

	osg::setGLExtensionFuncPtr(enable, "glEnable");
	osg::setGLExtensionFuncPtr(control, "glDebugMessageControl");
	osg::setGLExtensionFuncPtr(callback, "glDebugMessageCallback");

	if(!enable || !control || !callback) {
		context.releaseContext();
		throw std::runtime_error("collectGLDebugMessages: the context has no glDebugMessageCallback (KHR_debug)");
	}

	enable(GL_DEBUG_OUTPUT);
	enable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
	// Every severity (low ones are off by default): the report lists all a driver says.
	control(GL_DONT_CARE, GL_DONT_CARE, GL_DONT_CARE, 0, nullptr, GL_TRUE);
	callback(&receive, nullptr);
	context.releaseContext();
}

std::vector<GLDebugMessage> takeGLDebugMessages() {
	std::lock_guard<std::mutex> lock(collectedMutex);
	std::vector<GLDebugMessage> taken;

	taken.swap(collected);

	return taken;
}

void checkGLDebugMessages() {
	static constexpr std::size_t MAX_SHOWN = 3;
	const std::vector<GLDebugMessage> messages = takeGLDebugMessages();
	const GLDebugAllowlist* allowlist = nullptr;

	try {
		allowlist = &GLDebugAllowlist::committed();
	} catch(const std::runtime_error& e) {
		ADD_FAILURE() << e.what();
	}

	std::string errors;
	std::map<std::string, int> others;

	for(const GLDebugMessage& message : messages) {
		if(message.isError() && !(allowlist && allowlist->allows(message))) errors += "\n  " + message.describe();
		else others[message.describe()]++;
	}

	// A few of them: Mesa says the same thing with other numbers thousands of times a suite.
	std::size_t shown = 0;

	for(const auto& [text, count] : others) {
		if(shown++ == MAX_SHOWN) {
			std::cout << "GL debug messages (no failure): " << others.size() - MAX_SHOWN << " more distinct ones" << std::endl;
			break;
		}

		std::cout << "GL debug message (no failure), " << count << "x: " << text << std::endl;
	}

	if(!errors.empty()) ADD_FAILURE() << "GL debug messages of error type that " << OSGSLUG_GL_DEBUG_ALLOWLIST << " does not allow:" << errors;
}

TestRenderer::TestRenderer(int width, int height, double minGLVersion): HeadlessRenderer(width, height, minGLVersion, true) {
	collectGLDebugMessages(*this);
}

} // namespace osgSlug::test
