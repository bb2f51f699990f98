// osgSlug::Text's osgText API: placement, axis alignment, size modes, alignment, line spacing,
// maximum height, layout direction, color and queries. Pixels against the CPU composite renderer
// on both drawable paths; positions against osgText laying out the same words.

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include <osg/Camera>
#include <osg/Group>
#include <osg/io_utils>
#include <osgSlug/Text.hpp>
#include <osgText/Text>
#include <slughorn/composite_render.hpp>

#include "gl_harness.hpp"

namespace {

using namespace osgSlug::test;
using osgSlug::Text;

const std::string SANS = SLUGHORN_DATA_DIR "/DejaVuSans.ttf";
const std::string MIXED_HEBREW = "abc \xD7\x90\xD7\x91\xD7\x92 123 def";

osgSlug::Font* font() {
	static osg::ref_ptr<osgSlug::Font> f = [] {
		osg::ref_ptr<osgSlug::Atlas> atlas = new osgSlug::Atlas(512);
		osg::ref_ptr<osgSlug::Font> loaded = new osgSlug::Font(SANS, atlas.get());

		loaded->load();
		loaded->loadText(MIXED_HEBREW);
		atlas->build();
		atlas->packTextures();

		return loaded;
	}();

	return f.get();
}

osgText::Font* osgTextFont() {
	static osg::ref_ptr<osgText::Font> f = osgText::readFontFile(SANS);

	return f.get();
}

osg::ref_ptr<Text> makeText(Path path, const std::string& words, float height) {
	osg::ref_ptr<Text> text = new Text(font());

	text->setDrawPath(path == Path::SSBO ? osgSlug::ShapeDrawable::SSBO : osgSlug::ShapeDrawable::GL3);
	text->setCharacterSize(height);
	text->setText(words);

	return text;
}

// osgText at a glyph resolution fine enough (1/256 em) for positions to compare.
osg::ref_ptr<osgText::Text> makeOsgText(const std::string& words, float height) {
	osg::ref_ptr<osgText::Text> text = new osgText::Text;

	text->setFont(osgTextFont());
	text->setFontResolution(256, 256);
	text->setCharacterSize(height);
	text->setText(words);

	return text;
}

// The largest channel difference (1/255) between the image's columns [colOffset, colOffset +
// expected.width) and the CPU renderer's grid.
int worstIn(const osg::Image& image, const slughorn::render::ColorGrid& expected, uint32_t colOffset = 0) {
	int worst = 0;

	for(uint32_t row = 0; row < expected.height; row++) {
		for(uint32_t col = 0; col < expected.width; col++) {
			const slughorn::Color& want = expected.at(row, col);
			const unsigned char* got = image.data(colOffset + col, unsigned(image.t() - 1 - int(row)));
			const float channels[4] = {want.r, want.g, want.b, want.a};

			for(int c = 0; c < 4; c++) worst = std::max(worst, std::abs(int(std::lround(channels[c] * 255)) - int(got[c])));
		}
	}

	return worst;
}

std::size_t lit(const slughorn::render::ColorGrid& grid) {
	return std::size_t(std::count_if(grid.pixels.begin(), grid.pixels.end(), [](const slughorn::Color& c) { return c.a > 0.5f; }));
}

// A camera looking at the plane through `center` spanned by unit x and y head-on, x to the
// right and y up: the image is `frame` of that plane in units from `center`.
View headOn(const osg::Vec3d& center, const osg::Vec3d& x, const osg::Vec3d& y, const slughorn::GridFrame& frame) {
	View v = View::ortho(frame);
	const osg::Vec3d normal = x ^ y;

	v.view = osg::Matrixd::lookAt(center + normal * 5.0, center, y);
	v.projection = osg::Matrixd::ortho(frame.left, frame.left + frame.width / frame.pixelsPerEm, frame.top - frame.height / frame.pixelsPerEm, frame.top, 1.0, 10.0);

	return v;
}

struct Plane {
	Text::AxisAlignment axis;
	osgText::TextBase::AxisAlignment osgTextAxis;
	osg::Vec3d x;
	osg::Vec3d y;
};

// Where each plane takes local x and y (measured from osgText 3.6.5's setAxisAlignment).
const Plane PLANES[] = {
	{Text::XY_PLANE, osgText::TextBase::XY_PLANE, {1, 0, 0}, {0, 1, 0}},
	{Text::REVERSED_XY_PLANE, osgText::TextBase::REVERSED_XY_PLANE, {-1, 0, 0}, {0, 1, 0}},
	{Text::XZ_PLANE, osgText::TextBase::XZ_PLANE, {1, 0, 0}, {0, 0, 1}},
	{Text::REVERSED_XZ_PLANE, osgText::TextBase::REVERSED_XZ_PLANE, {-1, 0, 0}, {0, 0, 1}},
	{Text::YZ_PLANE, osgText::TextBase::YZ_PLANE, {0, 1, 0}, {0, 0, 1}},
	{Text::REVERSED_YZ_PLANE, osgText::TextBase::REVERSED_YZ_PLANE, {0, -1, 0}, {0, 0, 1}},
};

TEST(TextApi, EnumValuesAndDefaultsAreOsgText) {
	static_assert(int(Text::RIGHT_BOTTOM_BASE_LINE) == int(osgText::TextBase::RIGHT_BOTTOM_BASE_LINE));
	static_assert(int(Text::BASE_LINE) == int(osgText::TextBase::BASE_LINE));
	static_assert(int(Text::CENTER_CENTER) == int(osgText::TextBase::CENTER_CENTER));
	static_assert(int(Text::USER_DEFINED_ROTATION) == int(osgText::TextBase::USER_DEFINED_ROTATION));
	static_assert(int(Text::SCREEN) == int(osgText::TextBase::SCREEN));
	static_assert(int(Text::OBJECT_COORDS_WITH_MAXIMUM_SCREEN_SIZE_CAPPED_BY_FONT_HEIGHT) == int(osgText::TextBase::OBJECT_COORDS_WITH_MAXIMUM_SCREEN_SIZE_CAPPED_BY_FONT_HEIGHT));
	static_assert(int(Text::VERTICAL) == int(osgText::TextBase::VERTICAL));

	osg::ref_ptr<Text> ours = new Text;
	osg::ref_ptr<osgText::Text> theirs = new osgText::Text;

	EXPECT_EQ(ours->getCharacterHeight(), theirs->getCharacterHeight());
	EXPECT_EQ(ours->getCharacterAspectRatio(), theirs->getCharacterAspectRatio());
	EXPECT_EQ(int(ours->getCharacterSizeMode()), int(theirs->getCharacterSizeMode()));
	EXPECT_EQ(int(ours->getAlignment()), int(theirs->getAlignment()));
	EXPECT_EQ(int(ours->getAxisAlignment()), int(theirs->getAxisAlignment()));
	EXPECT_EQ(ours->getAutoRotateToScreen(), theirs->getAutoRotateToScreen());
	EXPECT_EQ(int(ours->getLayout()), int(theirs->getLayout()));
	EXPECT_EQ(ours->getLineSpacing(), theirs->getLineSpacing());
	EXPECT_EQ(ours->getMaximumWidth(), theirs->getMaximumWidth());
	EXPECT_EQ(ours->getMaximumHeight(), theirs->getMaximumHeight());
	EXPECT_EQ(ours->getColor(), theirs->getColor());
	EXPECT_EQ(ours->getPosition(), theirs->getPosition());
	EXPECT_EQ(ours->getMaximumScreenCharacterHeight(), float(theirs->getFontHeight()));
}

// setAxisAlignment sets the rotation and auto-rotation as osgText's does, whatever came before.
TEST(TextApi, AxisAlignmentSetsRotationAsOsgText) {
	osg::ref_ptr<Text> ours = new Text;
	osg::ref_ptr<osgText::Text> theirs = new osgText::Text;
	const osg::Quat tilt(0.3, osg::Vec3d(1, 1, 0));

	for(int axis = 0; axis <= int(Text::USER_DEFINED_ROTATION); axis++) {
		ours->setRotation(tilt);
		theirs->setRotation(tilt);
		ours->setAxisAlignment(Text::AxisAlignment(axis));
		theirs->setAxisAlignment(osgText::TextBase::AxisAlignment(axis));

		EXPECT_EQ(int(ours->getAxisAlignment()), axis);
		EXPECT_EQ(ours->getAutoRotateToScreen(), theirs->getAutoRotateToScreen()) << "axis " << axis;

		for(const osg::Vec3& v : {osg::Vec3(1, 0, 0), osg::Vec3(0, 1, 0)}) EXPECT_LT((ours->getRotation() * v - theirs->getRotation() * v).length(), 1e-6f) << "axis " << axis;
	}
}

// Each plane, viewed head-on from the side it reads from, draws the layout the CPU renders.
TEST(TextPlacement, EveryPlaneAndAUserRotationDrawTheLayoutAtThePosition) {
	const osg::Vec3 position(3, -2, 5);
	// Pixel centers off the glyphs' horizontal edges (at multiples of 1/2048 em), where the
	// float rounding of a sample decides whether a ray sees the edge, on the CPU as on the GPU.
	const slughorn::GridFrame frame{-4.13, 24.37, 2, 120, 64};
	const osg::Quat user(0.7, osg::Vec3d(0.3, -0.5, 0.8));

	for(Path path : {Path::SSBO, Path::GL3}) {
		for(int i = 0; i <= 6; i++) {
			osg::ref_ptr<Text> text = makeText(path, "Axis Wg", 16);
			osg::Vec3d x;
			osg::Vec3d y;

			text->setPosition(position);

			if(i < 6) {
				text->setAxisAlignment(PLANES[i].axis);
				x = PLANES[i].x;
				y = PLANES[i].y;
			} else {
				text->setRotation(user);
				text->setAxisAlignment(Text::USER_DEFINED_ROTATION);
				x = user * osg::Vec3d(1, 0, 0);
				y = user * osg::Vec3d(0, 1, 0);
			}

			osg::ref_ptr<osg::Image> image = render(geodeOf(text.get()).get(), headOn(osg::Vec3d(position), x, y, frame));
			const slughorn::render::ColorGrid expected = slughorn::render::renderComposite(*font()->getAtlas(), text->getComposite(), frame);

			ASSERT_GT(lit(expected), 300u);
			EXPECT_LE(worstIn(*image, expected), 3) << pathName(path) << " axis " << i;
		}
	}
}

// A perspective camera at `eye` looking at `center` (up `up`), 45 degrees, square image.
View perspective(const osg::Vec3d& eye, const osg::Vec3d& center, const osg::Vec3d& up, int size) {
	View v;

	v.view = osg::Matrixd::lookAt(eye, center, up);
	v.projection = osg::Matrixd::perspective(45.0, 1.0, 0.1, 1000.0);
	v.width = size;
	v.height = size;

	return v;
}

// What a camera sees of a plane facing it through `center`: local units from `center` at
// `pixelsPerUnit` (the perspective of a plane parallel to the image is a scale).
slughorn::GridFrame facingFrame(const View& view, const osg::Vec3d& center, double pixelsPerUnit) {
	const osg::Vec3d eye = center * view.view;
	const osg::Vec3d ndc = eye * view.projection;
	const double cx = (ndc.x() + 1) * 0.5 * view.width;
	const double cy = (ndc.y() + 1) * 0.5 * view.height;

	return {-cx / pixelsPerUnit, (view.height - cy) / pixelsPerUnit, pixelsPerUnit, uint32_t(view.width), uint32_t(view.height)};
}

double pixelsPerUnitAt(const View& view, const osg::Vec3d& center) {
	return view.projection(1, 1) * 0.5 * view.height / -(center * view.view).z();
}

// Two cameras in one frame, each in half of the image: an osg::Camera per half over one Text.
osg::ref_ptr<osg::Image> renderTwoViews(osg::Node* scene, const View& a, const View& b) {
	osg::ref_ptr<osg::Group> root = new osg::Group;
	int x = 0;

	for(const View* v : {&a, &b}) {
		osg::ref_ptr<osg::Camera> camera = new osg::Camera;

		camera->setReferenceFrame(osg::Transform::ABSOLUTE_RF);
		camera->setRenderOrder(osg::Camera::NESTED_RENDER);
		camera->setClearMask(0);
		camera->setViewport(x, 0, v->width, v->height);
		camera->setViewMatrix(v->view);
		camera->setProjectionMatrix(v->projection);
		camera->addChild(scene);
		root->addChild(camera.get());
		x += v->width;
	}

	View whole;

	whole.width = a.width + b.width;
	whole.height = a.height;

	return render(root.get(), whole);
}

// SCREEN: one Text seen by two cameras in one frame faces each of them, at the object size.
TEST(TextPlacement, ScreenAlignmentFacesEachCameraOfOneFrame) {
	const osg::Vec3d center(1, 2, -3);
	const View a = perspective(center + osg::Vec3d(0.3, -9, 2), center, {0.2, 0, 1}, 96);
	const View b = perspective(center + osg::Vec3d(14, 6, -5), center + osg::Vec3d(0.5, 0.5, 0), {0, 0.3, 1}, 96);

	for(Path path : {Path::SSBO, Path::GL3}) {
		osg::ref_ptr<Text> text = makeText(path, "Face", 3);

		text->setPosition(osg::Vec3(center));
		text->setAlignment(Text::CENTER_CENTER);
		text->setAxisAlignment(Text::SCREEN);

		osg::ref_ptr<osg::Image> image = renderTwoViews(geodeOf(text.get()).get(), a, b);
		int half = 0;

		for(const View* v : {&a, &b}) {
			const slughorn::render::ColorGrid expected = slughorn::render::renderComposite(*font()->getAtlas(), text->getComposite(), facingFrame(*v, center, pixelsPerUnitAt(*v, center)));

			ASSERT_GT(lit(expected), 100u);
			EXPECT_LE(worstIn(*image, expected, uint32_t(half * a.width)), 3) << pathName(path) << " camera " << half;
			half++;
		}
	}
}

// What computeMatrix gives for the camera that draws.
class MatrixAtDraw: public osg::Drawable::DrawCallback {
public:
	void drawImplementation(osg::RenderInfo& renderInfo, const osg::Drawable* drawable) const override {
		static_cast<const Text*>(drawable)->computeMatrix(matrix, renderInfo.getState());
		modelView = renderInfo.getState()->getModelViewMatrix();
		drawable->drawImplementation(renderInfo);
	}

	mutable osg::Matrix matrix;
	mutable osg::Matrix modelView;
};

// setAutoRotateToScreen after a rotation, as osgText composes them: the rotation turns the text
// within the screen plane of each camera.
TEST(TextPlacement, AutoRotationKeepsTheRotationWithinTheScreen) {
	osg::ref_ptr<Text> text = makeText(Path::SSBO, "Turn", 2);
	osg::ref_ptr<MatrixAtDraw> callback = new MatrixAtDraw;
	const double angle = osg::inDegrees(30.0);

	text->setRotation(osg::Quat(angle, osg::Vec3d(0, 0, 1)));
	text->setAutoRotateToScreen(true);
	EXPECT_EQ(text->getAxisAlignment(), Text::XY_PLANE);
	text->setDrawCallback(callback.get());

	for(const View& v : {perspective({3, -7, 4}, {0, 0, 0}, {0, 0, 1}, 64), perspective({-5, 2, -6}, {0.2, 0, 0}, {0, 1, 0}, 64)}) {
		render(geodeOf(text.get()).get(), v);

		const osg::Matrix toEye = callback->matrix * callback->modelView;
		osg::Vec3d x = osg::Matrix::transform3x3(osg::Vec3d(1, 0, 0), toEye);
		osg::Vec3d y = osg::Matrix::transform3x3(osg::Vec3d(0, 1, 0), toEye);

		x.normalize();
		y.normalize();
		EXPECT_LT((x - osg::Vec3d(std::cos(angle), std::sin(angle), 0)).length(), 1e-5);
		EXPECT_LT((y - osg::Vec3d(-std::sin(angle), std::cos(angle), 0)).length(), 1e-5);
	}
}

// SCREEN_COORDS: the character height in pixels, from near and far, head-on and at an angle;
// the position off the view (only its glyphs in it) still draws: it culls itself per camera.
TEST(TextPlacement, ScreenCoordsKeepThePixelSizeAtAnyDistance) {
	const osg::Vec3d center(0, 0, 0);

	for(Path path : {Path::SSBO, Path::GL3}) {
		osg::ref_ptr<Text> text = makeText(path, "Sized", 20);

		text->setAxisAlignment(Text::SCREEN);
		text->setCharacterSizeMode(Text::SCREEN_COORDS);
		text->setAlignment(Text::CENTER_CENTER);

		for(const View& v : {perspective({0, -4, 0}, center, {0, 0, 1}, 96), perspective({0, -400, 0}, center, {0, 0, 1}, 96),
				perspective({30, 25, 40}, center, {0, 0, 1}, 96), perspective({-2, 1, 3}, {0.5, 0.5, 0.5}, {1, 0, 0}, 96)}) {
			const slughorn::render::ColorGrid expected = slughorn::render::renderComposite(*font()->getAtlas(), text->getComposite(), facingFrame(v, center, 1.0));
			osg::ref_ptr<osg::Image> image = render(geodeOf(text.get()).get(), v);

			ASSERT_GT(lit(expected), 150u);
			EXPECT_LE(worstIn(*image, expected), 3) << pathName(path) << " eye " << osg::Vec3d(osg::Matrixd::inverse(v.view).getTrans());
		}

		// Left-aligned at a point 3 px left of the view: the point is outside, "Sized" inside.
		const View v = perspective({0, -50, 0}, center, {0, 0, 1}, 96);
		const osg::Vec3d outside(-(48.0 + 3.0) / pixelsPerUnitAt(v, center), 0, 0);

		text->setAlignment(Text::LEFT_CENTER);
		text->setPosition(osg::Vec3(outside));

		const slughorn::render::ColorGrid expected = slughorn::render::renderComposite(*font()->getAtlas(), text->getComposite(), facingFrame(v, outside, 1.0));
		osg::ref_ptr<osg::Image> image = render(geodeOf(text.get()).get(), v);

		ASSERT_GT(lit(expected), 150u);
		EXPECT_LE(worstIn(*image, expected), 3) << pathName(path) << " position off the view";
	}
}


// The capped mode: object size while the character height is at most the cap in pixels, the
// cap beyond (osgText's default 32 px, settable).
TEST(TextPlacement, CappedModeKeepsObjectSizeUpToTheCap) {
	for(Path path : {Path::SSBO, Path::GL3}) {
		osg::ref_ptr<Text> text = makeText(path, "Cap", 10);

		text->setCharacterSizeMode(Text::OBJECT_COORDS_WITH_MAXIMUM_SCREEN_SIZE_CAPPED_BY_FONT_HEIGHT);

		struct Case {
			double pixelsPerUnit; // of the camera
			float cap;
			double expected;      // pixels per local unit drawn
		};

		// 10 units at 2 px: 20 px, under 32; at 8 px: 80 px, capped to 32 (3.2 px per unit) or 16.
		for(const Case& c : {Case{2, 32, 2}, Case{8, 32, 3.2}, Case{8, 16, 1.6}}) {
			text->setMaximumScreenCharacterHeight(c.cap);

			const slughorn::GridFrame camera{-4 / c.pixelsPerUnit, 40 / c.pixelsPerUnit, c.pixelsPerUnit, 96, 56};
			const slughorn::GridFrame drawn{-4 / c.expected, 40 / c.expected, c.expected, 96, 56};
			const slughorn::render::ColorGrid expected = slughorn::render::renderComposite(*font()->getAtlas(), text->getComposite(), drawn);
			osg::ref_ptr<osg::Image> image = render(geodeOf(text.get()).get(), View::ortho(camera));

			ASSERT_GT(lit(expected), 100u);
			EXPECT_LE(worstIn(*image, expected), 3) << pathName(path) << " " << c.pixelsPerUnit << " px/unit, cap " << c.cap;
		}
	}
}

// osgText's glyph quads are its glyph boxes grown by a margin on every side: their centers are
// the boxes' centers, which must match ours (ink centers of our glyphs' shapes). A space's quad
// is empty; a space where a line wraps has none.
std::vector<osg::Vec2d> osgTextGlyphCenters(const osgText::Text& text) {
	std::vector<osg::Vec2d> centers;
	osg::Vec3 bl, br, tl, tr;

	osg::Matrix matrix;

	// The corners are before the vertical alignment, which osgText's matrix applies.
	text.computeMatrix(matrix);

	// Spaces have an empty quad (we draw no layer for them).
	for(unsigned int i = 0; text.getCharacterCorners(i, bl, br, tl, tr); i++) {
		if(bl != tr) {
			const osg::Vec3 center = (bl + tr) * 0.5f * matrix;

			centers.push_back(osg::Vec2d(center.x(), center.y()));
		}
	}

	return centers;
}

// 0 left, 1 center, 2 right.
int horizontalOf(Text::AlignmentType alignment) {
	return alignment < Text::LEFT_BASE_LINE ? int(alignment) / 3 : (int(alignment) - int(Text::LEFT_BASE_LINE)) % 3;
}

std::vector<osg::Vec2d> glyphCenters(const Text& text) {
	std::vector<osg::Vec2d> centers;

	for(const slughorn::Layer& layer : text.getComposite().layers) {
		const slughorn::Quad q = text.getAtlas()->getShape(layer.key)->computeQuad(layer.transform, layer.scale, 0);

		centers.push_back(osg::Vec2d(double(q.x0) + double(q.x1), double(q.y0) + double(q.y1)) * 0.5);
	}

	return centers;
}

// Every alignment, line spacing and wrapping of plain words: each glyph where osgText puts it
// and the same text box, within 2% of the character height (osgText's metrics are in 1/256 em).
TEST(TextLayout, AlignmentsSpacingAndWrappingPlaceGlyphsAsOsgText) {
	constexpr float HEIGHT = 100;
	const std::string paragraph = "The quick brown fox\njumps over the lazy dog";
	double worstOther = 0;
	double worstWrappedRight = 0;
	double worstBox = 0;

	for(float spacing : {0.0f, 0.25f}) {
		for(float width : {0.0f, 700.0f}) {
			for(int alignment = 0; alignment <= int(Text::RIGHT_BOTTOM_BASE_LINE); alignment++) {
				osg::ref_ptr<Text> ours = makeText(Path::SSBO, paragraph, HEIGHT);
				osg::ref_ptr<osgText::Text> theirs = makeOsgText(paragraph, HEIGHT);

				ours->setLineSpacing(spacing);
				ours->setMaximumWidth(width);
				ours->setAlignment(Text::AlignmentType(alignment));
				theirs->setLineSpacing(spacing);
				theirs->setMaximumWidth(width);
				theirs->setAlignment(osgText::TextBase::AlignmentType(alignment));

				const std::string what = "alignment " + std::to_string(alignment) + " spacing " + std::to_string(spacing) + " width " + std::to_string(width);
				// osgText right-aligns a line that follows a wrap 2-3% of the height further left
				// than its advance gives (unwrapped lines agree within 0.5%); ours is the advance.
				const bool wrappedRight = width > 0 && horizontalOf(Text::AlignmentType(alignment)) == 2;
				const double tolerance = (wrappedRight ? 0.035 : 0.02) * HEIGHT;
				double& worst = wrappedRight ? worstWrappedRight : worstOther;
				const std::vector<osg::Vec2d> a = glyphCenters(*ours);
				const std::vector<osg::Vec2d> b = osgTextGlyphCenters(*theirs);

				EXPECT_EQ(ours->getLineCount(), theirs->getLineCount()) << what;
				ASSERT_EQ(a.size(), b.size()) << what;

				for(std::size_t i = 0; i < a.size(); i++) {
					worst = std::max(worst, (a[i] - b[i]).length());
					EXPECT_LT((a[i] - b[i]).length(), tolerance) << what << " glyph " << i;
				}

				const osg::BoundingBox box = ours->getTextBoundingBox();
				const osg::BoundingBox expected = theirs->getBoundingBox();

				for(unsigned int c = 0; c < 8; c += 7) {
					worstBox = std::max(worstBox, double((box.corner(c) - expected.corner(c)).length()));
					EXPECT_LT((box.corner(c) - expected.corner(c)).length(), tolerance) << what << " box corner " << c;
				}
			}
		}
	}

	std::printf("    worst glyph center %.3f (right-aligned wrapped lines %.3f), text box corner %.3f; character height %g\n", worstOther, worstWrappedRight, worstBox, double(HEIGHT));
}

// Alignments through the GPU: the aligned layout, drawn where the CPU draws it, on both paths.
TEST(TextLayout, AlignmentsDrawAsTheCpuRenderer) {
	// Pixel centers off the glyphs' horizontal edges, as above.
	const slughorn::GridFrame frame{-60.13, 40.37, 1, 120, 80};

	for(Path path : {Path::SSBO, Path::GL3}) {
		for(int alignment = 0; alignment <= int(Text::RIGHT_BOTTOM_BASE_LINE); alignment++) {
			osg::ref_ptr<Text> text = makeText(path, "Top\nBase gy", 16);

			text->setAlignment(Text::AlignmentType(alignment));

			const slughorn::render::ColorGrid expected = slughorn::render::renderComposite(*font()->getAtlas(), text->getComposite(), frame);
			osg::ref_ptr<osg::Image> image = render(geodeOf(text.get()).get(), View::ortho(frame));

			ASSERT_GT(lit(expected), 150u);
			EXPECT_LE(worstIn(*image, expected), 3) << pathName(path) << " alignment " << alignment;
		}
	}
}

// The maximum height leaves out the lines that reach below it (a line takes the character
// height; the ones after take the spacing too).
TEST(TextLayout, MaximumHeightLeavesOutTheLinesBelowIt) {
	osg::ref_ptr<Text> text = makeText(Path::SSBO, "one\ntwo\nthree\nfour", 10);

	text->setLineSpacing(0.5f);
	EXPECT_EQ(text->getLineCount(), 4u);

	const std::size_t all = text->getComposite().layers.size();

	for(const auto& [height, lines] : std::initializer_list<std::pair<float, unsigned>>{{9.9f, 0u}, {10.0f, 1u}, {24.9f, 1u}, {25.0f, 2u}, {40.0f, 3u}, {1000.0f, 4u}, {0.0f, 4u}}) {
		text->setMaximumHeight(height);
		EXPECT_EQ(text->getMaximumHeight(), height);
		EXPECT_EQ(text->getLineCount(), lines) << "maximum height " << height;
	}

	EXPECT_EQ(text->getComposite().layers.size(), all);
	text->setMaximumHeight(25);
	EXPECT_EQ(text->getComposite().layers.size(), std::string("onetwo").size());

	// Baselines 15 apart: the second one at -15.
	EXPECT_NEAR(double(text->getComposite().layers.back().transform.y), -15.0, 1e-4);
}

// RIGHT_TO_LEFT is the paragraphs' base direction: the bidi order FriBiDi gives for it.
TEST(TextLayout, RightToLeftLayoutIsTheBaseDirection) {
	osg::ref_ptr<Text> text = makeText(Path::SSBO, MIXED_HEBREW, 20);
	const auto keys = [&text] {
		std::vector<slughorn::Key> k;

		for(const slughorn::Layer& layer : text->getComposite().layers) k.push_back(layer.key);

		return k;
	};
	const auto expected = [](slughorn::text::Direction direction) {
		slughorn::text::LayoutOptions options;
		std::vector<slughorn::Key> k;

		options.direction = direction;

		for(const slughorn::text::Line& line : font()->layout(MIXED_HEBREW, options).lines) {
			for(const slughorn::text::PlacedGlyph& g : line.glyphs) {
				if(!font()->getAtlas()->getShape(font()->glyphKey(g.glyphIndex))->empty()) k.push_back(font()->glyphKey(g.glyphIndex));
			}
		}

		return k;
	};

	text->setLayout(Text::RIGHT_TO_LEFT);
	EXPECT_EQ(text->getLayout(), Text::RIGHT_TO_LEFT);
	EXPECT_EQ(keys(), expected(slughorn::text::Direction::RightToLeft));
	// "def" comes first from the left in a right-to-left paragraph.
	EXPECT_EQ(keys().front(), slughorn::Key('d'));

	text->setLayout(Text::LEFT_TO_RIGHT);
	EXPECT_EQ(text->getLayout(), Text::LEFT_TO_RIGHT);
	EXPECT_EQ(keys(), expected(slughorn::text::Direction::LeftToRight));
	EXPECT_EQ(keys().front(), slughorn::Key('a'));

	// VERTICAL (test_text_vertical.cpp) keeps the base direction for when it is left.
	text->setLayout(Text::VERTICAL);
	EXPECT_EQ(text->getLayout(), Text::VERTICAL);
	EXPECT_EQ(text->getDirection(), osgSlug::Font::Direction::LeftToRight);
}

// Color and the queries: getColor as set, getCharacterHeight, getLineCount, and getBoundingBox
// (the text box through the placement) as osgText gives them. The aspect ratio narrows the
// whole line (osgText 3.6.5 narrows each glyph but keeps the advances: "HH" at aspect 2 is as
// wide as at 1, so boxes are compared at aspect 1).
TEST(TextApi, ColorAndQueriesAsOsgText) {
	osg::ref_ptr<Text> ours = makeText(Path::SSBO, "Hg\nWide line", 100);
	osg::ref_ptr<osgText::Text> theirs = makeOsgText("Hg\nWide line", 100);
	const osg::Vec4 orange(1, 0.5f, 0, 0.75f);
	const osg::Vec3 position(10, 20, 30);

	ours->setColor(orange);
	EXPECT_EQ(ours->getColor(), orange);

	for(const slughorn::Layer& layer : ours->getComposite().layers) EXPECT_EQ(layer.color, (slughorn::Color{1, 0.5f, 0, 0.75f}));

	ours->setPosition(position);
	ours->setAxisAlignment(Text::XZ_PLANE);
	theirs->setPosition(position);
	theirs->setAxisAlignment(osgText::TextBase::XZ_PLANE);

	EXPECT_EQ(ours->getCharacterHeight(), 100.0f);
	EXPECT_EQ(ours->getLineCount(), 2u);
	EXPECT_EQ(ours->getLineCount(), theirs->getLineCount());

	const osg::BoundingBox a = ours->getBoundingBox();
	const osg::BoundingBox b = theirs->getBoundingBox();

	EXPECT_LT((a._min - b._min).length(), 2.0f) << a._min << " vs " << b._min;
	EXPECT_LT((a._max - b._max).length(), 2.0f) << a._max << " vs " << b._max;

	ours->setCharacterSize(100, 2);
	EXPECT_EQ(ours->getCharacterAspectRatio(), 2.0f);

	const osg::BoundingBox narrow = ours->getBoundingBox();

	EXPECT_NEAR(narrow.xMin() - position.x(), 0.5f * (a.xMin() - position.x()), 1e-3f);
	EXPECT_NEAR(narrow.xMax() - position.x(), 0.5f * (a.xMax() - position.x()), 1e-3f);
	EXPECT_EQ(narrow.zMax(), a.zMax());
}

TEST(TextApi, InvalidSizesAndSpacingAreNamed) {
	osg::ref_ptr<Text> text = new Text(font());
	const auto message = [](const std::function<void()>& call) {
		try {
			call();
		} catch(const std::invalid_argument& e) {
			return std::string(e.what());
		}

		return std::string("no exception");
	};

	EXPECT_EQ(message([&] { text->setCharacterSize(0); }), "osgSlug::Text::setCharacterSize: 0.000000 must be finite and > 0");
	EXPECT_EQ(message([&] { text->setCharacterSize(10, -1); }), "osgSlug::Text::setCharacterSize (aspect ratio): -1.000000 must be finite and > 0");
	EXPECT_EQ(message([&] { text->setMaximumScreenCharacterHeight(std::nanf("")); }), "osgSlug::Text::setMaximumScreenCharacterHeight: nan must be finite and > 0");
	EXPECT_EQ(message([&] { text->setLineSpacing(INFINITY); }), "osgSlug::Text::setLineSpacing: inf is not finite");
	EXPECT_EQ(message([&] { text->setMaximumHeight(std::nanf("")); }), "osgSlug::Text::setMaximumHeight: NaN");
	EXPECT_EQ(text->getCharacterHeight(), 32.0f);
}

} // namespace
