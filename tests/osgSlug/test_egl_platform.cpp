// The EGL platform a headless context opens: the order OSGSLUG_EGL_PLATFORM asks for, a clear
// error for a value it does not know, what the context reports it runs on, and the device
// platform (how a GPU is reached without X; Mesa lists llvmpipe as a software device) drawing
// what the surfaceless one draws.

#include <gtest/gtest.h>

#include <cstdlib>
#include <optional>
#include <string>

#include <osgSlug/HeadlessRenderer.hpp>

#include "../slughorn/test_shapes.hpp"
#include "gl_harness.hpp"

namespace {

using namespace osgSlug::test;
using osgSlug::EGLPlatform;

// OSGSLUG_EGL_PLATFORM set to `value` for one scope, then restored.
class ScopedPlatformRequest {
public:
	explicit ScopedPlatformRequest(const char* value) {
		if(const char* old = std::getenv(NAME)) _old = old;

		setenv(NAME, value, 1);
	}

	~ScopedPlatformRequest() {
		if(_old) setenv(NAME, _old->c_str(), 1);
		else unsetenv(NAME);
	}

	ScopedPlatformRequest(const ScopedPlatformRequest&) = delete;
	ScopedPlatformRequest& operator=(const ScopedPlatformRequest&) = delete;

private:
	static constexpr const char* NAME = "OSGSLUG_EGL_PLATFORM";
	std::optional<std::string> _old;
};

TEST(EGLPlatform, OrderFollowsTheRequest) {
	const std::vector<EGLPlatform> fallback = {EGLPlatform::Surfaceless, EGLPlatform::Device};

	EXPECT_EQ(osgSlug::eglPlatformOrder(nullptr), fallback);
	EXPECT_EQ(osgSlug::eglPlatformOrder(""), fallback);
	EXPECT_EQ(osgSlug::eglPlatformOrder("auto"), fallback);
	EXPECT_EQ(osgSlug::eglPlatformOrder("surfaceless"), std::vector<EGLPlatform>{EGLPlatform::Surfaceless});
	EXPECT_EQ(osgSlug::eglPlatformOrder("device"), std::vector<EGLPlatform>{EGLPlatform::Device});
	EXPECT_THROW(osgSlug::eglPlatformOrder("x11"), std::invalid_argument);
}

TEST(EGLPlatform, UnknownRequestIsAnErrorNamingIt) {
	const ScopedPlatformRequest request("wayland");

	try {
		osgSlug::HeadlessRenderer renderer(8, 8);
		FAIL() << "realized on an unknown platform request";
	} catch(const std::runtime_error& e) {
		EXPECT_NE(std::string(e.what()).find("OSGSLUG_EGL_PLATFORM=wayland"), std::string::npos) << e.what();
	}
}

TEST(EGLPlatform, ContextNamesWhatItRunsOn) {
	const ScopedPlatformRequest request("surfaceless");
	TestRenderer renderer(8, 8);

	EXPECT_EQ(renderer.context()->eglPlatform(), "surfaceless (Mesa)");
	EXPECT_FALSE(renderer.context()->eglVendor().empty());
	EXPECT_FALSE(renderer.context()->glVendor().empty());
	EXPECT_FALSE(renderer.context()->glRenderer().empty());
}

// Traits::glContextFlags reach eglCreateContext: a bit EGL does not define is refused, and the
// error names the flags.
TEST(EGLPlatform, ContextFlagsReachEGL) {
	osg::ref_ptr<osg::GraphicsContext::Traits> traits = osgSlug::EGLGraphicsContext::defaultTraits(8, 8, true);

	EXPECT_EQ(traits->glContextFlags, 1u);

	traits->glContextFlags = 0x80;

	osg::ref_ptr<osgSlug::EGLGraphicsContext> context = new osgSlug::EGLGraphicsContext(traits.get());

	EXPECT_FALSE(context->realize());
	EXPECT_NE(context->error().find("with context flags 0x80"), std::string::npos) << context->error();
}

// A ring through the device platform: the same pixels as through the surfaceless one (the GL
// tests' renderer), within the GPU tests' 2/255.
TEST(EGLPlatform, DevicePlatformDrawsWhatSurfacelessDraws) {
	osg::ref_ptr<osgSlug::Atlas> atlas = new osgSlug::Atlas(64);
	slughorn::Atlas::ShapeInfo info;

	info.curves = slughorn::test::joined(slughorn::test::circle(0.5, 0.5, 0.45, 16), slughorn::test::circle(0.5, 0.5, 0.3, 16, true));
	atlas->addShape(slughorn::Key("ring"), info);
	atlas->build();
	atlas->packTextures();

	slughorn::CompositeShape composite;
	slughorn::Layer layer;

	layer.key = slughorn::Key("ring");
	composite.layers.push_back(layer);

	const View view = View::ortho({-0.1, 1.1, 40, 48, 48});
	const osg::ref_ptr<osg::Geode> scene = geodeOf(makeDrawable(Path::SSBO, atlas.get(), composite).get());
	const osg::ref_ptr<osg::Image> surfaceless = render(scene.get(), view);

	const ScopedPlatformRequest request("device");
	TestRenderer device(view.width, view.height, 4.3);

	EXPECT_EQ(device.context()->eglPlatform().rfind("device ", 0), 0u) << device.context()->eglPlatform();

	device.camera()->setViewMatrix(view.view);
	device.camera()->setProjectionMatrix(view.projection);
	device.setSceneData(scene.get());

	const osg::ref_ptr<osg::Image> image = device.render(1);
	int lit = 0;
	int worst = 0;

	for(int row = 0; row < view.height; row++) {
		for(int col = 0; col < view.width; col++) {
			const int a = surfaceless->data(unsigned(col), unsigned(row))[3];
			const int b = image->data(unsigned(col), unsigned(row))[3];

			lit += a > 0;
			worst = std::max(worst, std::abs(a - b));
		}
	}

	EXPECT_GT(lit, 200);
	EXPECT_LE(worst, 2);
}

} // namespace
