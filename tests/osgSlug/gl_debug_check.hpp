#pragma once

// The GL tests' KHR_debug check: every test context is a debug context whose messages are
// collected (GL_DEBUG_OUTPUT_SYNCHRONOUS, so a message arrives on the thread of the call that
// caused it), and each test fails when an error or undefined-behaviour message arrived during it
// that gl_debug_allowlist.txt does not allow. Other messages are printed, not failures.

#include <cstdint>
#include <istream>
#include <string>
#include <vector>

#include <osgSlug/HeadlessRenderer.hpp>

namespace osgSlug::test {

struct GLDebugMessage {
	uint32_t source = 0;
	uint32_t type = 0;
	uint32_t id = 0;
	uint32_t severity = 0;
	std::string text;

	// GL_DEBUG_TYPE_ERROR or GL_DEBUG_TYPE_UNDEFINED_BEHAVIOR: what fails a test.
	bool isError() const;

	// "error (api, high): GL_INVALID_ENUM in ...".
	std::string describe() const;
};

// Known messages that do not fail a test. One entry a line, "<text> -- <why>": a message whose
// text contains <text> is allowed, a '*' in <text> standing for any characters (an object name
// or number); '#' starts a comment line. Throws std::runtime_error naming `name` and the line of
// an entry without a reason or without text.
class GLDebugAllowlist {
public:
	static GLDebugAllowlist parse(std::istream& in, const std::string& name);

	// tests/osgSlug/gl_debug_allowlist.txt, read once (its error, if any, rethrown on each call).
	static const GLDebugAllowlist& committed();

	bool allows(const GLDebugMessage& message) const;

	std::size_t size() const { return _texts.size(); }

private:
	std::vector<std::string> _texts;
};

// Makes `renderer`'s context (a debug context) send every message, of any severity, to the
// collection. Throws std::runtime_error when the context is no debug context or lacks
// glDebugMessageCallback.
void collectGLDebugMessages(HeadlessRenderer& renderer);

// The same for a realized context of one's own (a viewer's slave camera).
void collectGLDebugMessages(EGLGraphicsContext& context);

// The messages collected since the last call (all contexts, every thread), in arrival order.
std::vector<GLDebugMessage> takeGLDebugMessages();

// Takes the collected messages, prints those that are not errors, and adds a gtest failure
// listing the errors the committed allowlist does not allow: what runs after every test.
void checkGLDebugMessages();

// A HeadlessRenderer on a debug context whose messages are collected: every GL test's renderer.
class TestRenderer: public HeadlessRenderer {
public:
	TestRenderer(int width, int height, double minGLVersion = 3.3);
};

} // namespace osgSlug::test
