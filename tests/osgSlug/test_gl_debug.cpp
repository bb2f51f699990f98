#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <sstream>
#include <stdexcept>

#include <osg/Drawable>
#include <osg/GLExtensions>

#include "gl_debug_check.hpp"
#include "gl_harness.hpp"

namespace {

using namespace osgSlug::test;

// Runs `call` with the context current each time it is drawn: GL calls of a test's own, made
// where osgSlug's drawables make theirs.
class CallDrawable: public osg::Drawable {
public:
	explicit CallDrawable(std::function<void(osg::State&)> call): _call(std::move(call)) {
		setInitialBound(osg::BoundingBox(-0.5f, -0.5f, 0.0f, 0.5f, 0.5f, 0.0f));
		setCullingActive(false);
		setUseDisplayList(false);
	}

	void drawImplementation(osg::RenderInfo& info) const override { _call(*info.getState()); }

private:
	std::function<void(osg::State&)> _call;
};

void drawCalling(std::function<void(osg::State&)> call) {
	render(geodeOf(new CallDrawable(std::move(call))).get(), View{});
}

void insertMessage(GLenum type, const char* text) {
	drawCalling([type, text](osg::State&) {
		PFNGLDEBUGMESSAGEINSERTPROC insert = nullptr;

		osg::setGLExtensionFuncPtr(insert, "glDebugMessageInsert");
		ASSERT_NE(insert, nullptr);
		insert(GL_DEBUG_SOURCE_APPLICATION, type, 1, GL_DEBUG_SEVERITY_HIGH, -1, text);
	});
}

TEST(GLDebug, TestContextsAreDebugContextsOthersAreNot) {
	EXPECT_TRUE(renderer(8, 8).debugContext());
	EXPECT_FALSE(osgSlug::HeadlessRenderer(8, 8).debugContext());
}

// What every GL test relies on: a GL error during a test fails it, and the failure names the call.
TEST(GLDebug, InvalidCallFailsTheTestNamingTheCall) {
	drawCalling([](osg::State& state) { state.get<osg::GLExtensions>()->glBindBuffer(GL_TEXTURE_2D, 0); });

	EXPECT_NONFATAL_FAILURE(checkGLDebugMessages(), "glBindBuffer");
}

TEST(GLDebug, UndefinedBehaviourFailsOtherTypesDoNot) {
	insertMessage(GL_DEBUG_TYPE_UNDEFINED_BEHAVIOR, "slughorn test: undefined behaviour");

	EXPECT_NONFATAL_FAILURE(checkGLDebugMessages(), "slughorn test: undefined behaviour");

	insertMessage(GL_DEBUG_TYPE_PERFORMANCE, "slughorn test: a performance note");

	const std::vector<GLDebugMessage> messages = takeGLDebugMessages();
	const auto note = std::find_if(messages.begin(), messages.end(), [](const GLDebugMessage& m) { return m.text == "slughorn test: a performance note"; });

	ASSERT_NE(note, messages.end());
	EXPECT_EQ(note->type, uint32_t(GL_DEBUG_TYPE_PERFORMANCE));
	EXPECT_FALSE(note->isError());

	// The check itself passes on it (a failure here fails this test).
	insertMessage(GL_DEBUG_TYPE_PERFORMANCE, "slughorn test: a performance note");
	checkGLDebugMessages();
}

TEST(GLDebugAllowlist, AllowsMessagesContainingAnEntry) {
	std::istringstream in("# a comment\n\nGL_INVALID_ENUM in glFoo -- the driver's own call\n");
	const GLDebugAllowlist allowlist = GLDebugAllowlist::parse(in, "list.txt");
	GLDebugMessage message;

	message.type = GL_DEBUG_TYPE_ERROR;
	message.text = "GL_INVALID_ENUM in glFoo(target 0x1)";

	EXPECT_EQ(allowlist.size(), 1u);
	EXPECT_TRUE(allowlist.allows(message));

	message.text = "GL_INVALID_ENUM in glBar(target 0x1)";
	EXPECT_FALSE(allowlist.allows(message));
}

TEST(GLDebugAllowlist, AStarMatchesAnyCharacters) {
	std::istringstream in("glUseProgram(program * not linked) -- a reason\n");
	const GLDebugAllowlist allowlist = GLDebugAllowlist::parse(in, "list.txt");
	GLDebugMessage message;

	message.text = "GL_INVALID_OPERATION in glUseProgram(program 4 not linked)";
	EXPECT_TRUE(allowlist.allows(message));

	message.text = "GL_INVALID_OPERATION in glUseProgram(program 4 linked)";
	EXPECT_FALSE(allowlist.allows(message));

	message.text = "not linked) glUseProgram(program 4";
	EXPECT_FALSE(allowlist.allows(message));
}

TEST(GLDebugAllowlist, AnEntryNeedsTextAndAReason) {
	for(const char* text : {"ok -- fine\nGL_INVALID_ENUM in glFoo\n", "ok -- fine\nGL_INVALID_ENUM in glFoo -- \n", "ok -- fine\n -- no text\n"}) {
		std::istringstream in(text);

		try {
			GLDebugAllowlist::parse(in, "list.txt");
			ADD_FAILURE() << "accepted: " << text;
		} catch(const std::runtime_error& e) {
			EXPECT_NE(std::string(e.what()).find("list.txt:2: "), std::string::npos) << e.what();
		}
	}

	EXPECT_NO_THROW(GLDebugAllowlist::committed());
}

} // namespace
