// An osgText scene ported to osgSlug: createScene() is written as an osgText program is (labels
// at positions in a 3D scene, SCREEN-aligned labels, SCREEN_COORDS sizes, a wrapped paragraph,
// an outline, a bounding box) against the text class it is given, and the port is the choice of
// that class: osgSlug::Text instead of osgText::Text, nothing else. Rendered headless through
// EGL into a PNG; --osgtext renders the same scene with osgText::Text to compare.
//
//   osgslug-text-port [out.png] [--osgtext] [--size N]

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string>

#include <osg/Geode>
#include <osg/Geometry>
#include <osg/Group>
#include <osgSlug/HeadlessRenderer.hpp>
#include <osgSlug/Text.hpp>
#include <osgText/Text>

namespace {

const std::string FONT = SLUGHORN_DATA_DIR "/DejaVuSans.ttf";

// A grey floor of 200 x 200 units at z = 0 for the labels to stand over.
osg::ref_ptr<osg::Geode> createFloor() {
	osg::ref_ptr<osg::Geometry> floor = new osg::Geometry;
	osg::ref_ptr<osg::Vec3Array> corners = new osg::Vec3Array;
	osg::ref_ptr<osg::Vec4Array> colors = new osg::Vec4Array;

	corners->push_back({-100, -100, 0});
	corners->push_back({100, -100, 0});
	corners->push_back({100, 100, 0});
	corners->push_back({-100, 100, 0});
	colors->push_back({0.25f, 0.27f, 0.3f, 1});
	floor->setVertexArray(corners.get());
	floor->setColorArray(colors.get(), osg::Array::BIND_OVERALL);
	floor->addPrimitiveSet(new osg::DrawArrays(GL_QUADS, 0, 4));

	osg::ref_ptr<osg::Geode> geode = new osg::Geode;

	geode->addDrawable(floor.get());

	return geode;
}

// The scene of an osgText program, for TextClass = osgText::Text or osgSlug::Text.
template <class TextClass>
osg::ref_ptr<osg::Node> createScene() {
	osg::ref_ptr<osg::Group> root = new osg::Group;
	osg::ref_ptr<osg::Geode> geode = new osg::Geode;

	root->addChild(createFloor());
	root->addChild(geode);

	// A title lying on the floor, outlined, with its bounding box.
	osg::ref_ptr<TextClass> title = new TextClass;

	title->setFont(FONT);
	title->setCharacterSize(18.0f);
	title->setPosition(osg::Vec3(0, -70, 0.5f));
	title->setAlignment(TextClass::CENTER_BASE_LINE);
	title->setColor(osg::Vec4(1.0f, 0.85f, 0.3f, 1.0f));
	title->setBackdropType(TextClass::OUTLINE);
	title->setBackdropColor(osg::Vec4(0.1f, 0.05f, 0.0f, 1.0f));
	title->setBackdropOffset(0.06f);
	title->setDrawMode(TextClass::TEXT | TextClass::BOUNDINGBOX | TextClass::FILLEDBOUNDINGBOX);
	title->setBoundingBoxColor(osg::Vec4(0.0f, 0.0f, 0.0f, 0.4f));
	title->setBoundingBoxMargin(2.0f);
	title->setText("Ported from osgText");
	geode->addDrawable(title.get());

	// A wrapped paragraph standing up on the XZ plane.
	osg::ref_ptr<TextClass> paragraph = new TextClass;

	paragraph->setFont(FONT);
	paragraph->setCharacterSize(8.0f);
	paragraph->setAxisAlignment(TextClass::XZ_PLANE);
	paragraph->setPosition(osg::Vec3(-90, 60, 70));
	paragraph->setAlignment(TextClass::LEFT_TOP);
	paragraph->setMaximumWidth(180.0f);
	paragraph->setLineSpacing(0.25f);
	paragraph->setColor(osg::Vec4(0.85f, 0.9f, 1.0f, 1.0f));
	paragraph->setText("The same scene graph, the same setters and the same enums: labels at positions, labels that "
	                   "face the camera, labels of a constant pixel size, a wrapped paragraph, an outline and a "
	                   "bounding box. Only the class of the text changed.");
	geode->addDrawable(paragraph.get());

	// Markers over the floor: SCREEN-aligned labels in object size and in pixels.
	const char* names[] = {"north", "east", "south", "west"};
	const osg::Vec3 places[] = {{30, 30, 30}, {80, 0, 15}, {-30, -30, 15}, {-80, 0, 15}};

	for(int i = 0; i < 4; i++) {
		osg::ref_ptr<TextClass> label = new TextClass;

		label->setFont(FONT);
		label->setPosition(places[i]);
		label->setAxisAlignment(TextClass::SCREEN);
		label->setAlignment(TextClass::CENTER_CENTER);
		label->setBackdropType(TextClass::DROP_SHADOW_BOTTOM_RIGHT);

		if(i % 2 == 0) {
			label->setCharacterSize(10.0f);
			label->setColor(osg::Vec4(0.6f, 1.0f, 0.6f, 1.0f));
		} else {
			label->setCharacterSizeMode(TextClass::SCREEN_COORDS);
			label->setCharacterSize(24.0f);
			label->setColor(osg::Vec4(1.0f, 0.6f, 0.6f, 1.0f));
		}

		label->setText(names[i]);
		geode->addDrawable(label.get());
	}

	return root;
}

} // namespace

int main(int argc, char** argv) {
	std::string out = "out/text-port.png";
	bool osgText = false;
	int size = 1024;

	for(int i = 1; i < argc; i++) {
		if(!std::strcmp(argv[i], "--osgtext")) osgText = true;
		else if(!std::strcmp(argv[i], "--size") && i + 1 < argc) size = std::atoi(argv[++i]);
		else if(argv[i][0] == '-') {
			std::fprintf(stderr, "usage: osgslug-text-port [out.png] [--osgtext] [--size N]\n");
			return 2;
		}
		else out = argv[i];
	}

	try {
		osgSlug::HeadlessRenderer renderer(size, size * 3 / 4, 3.3);

		// A camera above and south of the floor, looking at its middle.
		renderer.camera()->setViewMatrixAsLookAt(osg::Vec3d(40, -260, 170), osg::Vec3d(0, 0, 20), osg::Vec3d(0, 0, 1));
		renderer.camera()->setProjectionMatrixAsPerspective(40.0, 4.0 / 3.0, 10.0, 2000.0);
		renderer.camera()->setClearColor(osg::Vec4(0.08f, 0.09f, 0.11f, 1.0f));
		renderer.setSceneData(osgText ? createScene<osgText::Text>().get() : createScene<osgSlug::Text>().get());
		osgSlug::writePNG(*renderer.render(), out);
	} catch(const std::exception& error) {
		std::fprintf(stderr, "osgslug-text-port: %s\n", error.what());
		return 1;
	}

	std::printf("%s\n", out.c_str());

	return 0;
}
