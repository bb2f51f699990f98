// The subdivided drawables in scene files: the ShapeDrawable fields with the mesh steps and the
// displaced mesh before `Compiled`, so that a drawable read compiles once, over its mesh. A
// PositionCallback is code, which a file cannot hold: what is written is every position the
// callback gave while the drawable compiled ((u, v) and the point), and what is read back is a
// callback that gives those positions again, so the saved layers draw the same mesh. A (u, v) the
// saved drawable never asked for (its layers changed after the read) takes the nearest saved
// position, with a warning.

#include <bit>
#include <string>
#include <cstdint>
#include <limits>
#include <memory>
#include <mutex>
#include <unordered_map>
#include <vector>

#include <osg/Notify>
#include <osgDB/InputStream>
#include <osgDB/ObjectWrapper>
#include <osgDB/OutputStream>
#include <osgDB/Serializer>
#include <osgSlug/SubdividedDrawable.hpp>

#include "ShapeDrawableFields.hpp"
#include "StreamValues.hpp"

namespace {

using slughorn::slug_t;

struct MeshPoint {
	slug_t u;
	slug_t v;
	osg::Vec3 position;
};

uint64_t meshKey(slug_t u, slug_t v) {
	return uint64_t(std::bit_cast<uint32_t>(u)) << 32 | std::bit_cast<uint32_t>(v);
}

// What the callback gave at every (u, v) that compiling `drawable` asked for.
template<class Drawable>
std::vector<MeshPoint> recordMesh(const Drawable& drawable) {
	auto points = std::make_shared<std::vector<MeshPoint>>();
	const osgSlug::PositionCallback callback = drawable.getPositionCallback();
	osg::ref_ptr<Drawable> copy = new Drawable(drawable, osg::CopyOp::SHALLOW_COPY);

	copy->setPositionCallback([points, callback](slug_t u, slug_t v) {
		const osg::Vec3 p = callback(u, v);

		points->push_back({u, v, p});

		return p;
	});
	copy->compile();

	return *points;
}

// The positions of a saved mesh as a callback.
osgSlug::PositionCallback savedMesh(std::vector<MeshPoint> points, const std::string& name) {
	auto byKey = std::make_shared<std::unordered_map<uint64_t, osg::Vec3>>();
	auto all = std::make_shared<std::vector<MeshPoint>>(std::move(points));
	auto warned = std::make_shared<std::once_flag>();

	for(const MeshPoint& p : *all) byKey->emplace(meshKey(p.u, p.v), p.position);

	return [byKey, all, warned, name](slug_t u, slug_t v) {
		if(const auto found = byKey->find(meshKey(u, v)); found != byKey->end()) return found->second;

		std::call_once(*warned, [&] {
			OSG_WARN << "osgSlug::SubdividedDrawable '" << name << "' read from a scene file: its mesh was saved as positions, and (" << u << ", " << v
					 << ") is not one of them; such points take the nearest saved position" << std::endl;
		});

		osg::Vec3 nearest;
		slug_t best = std::numeric_limits<slug_t>::infinity();

		for(const MeshPoint& p : *all) {
			const slug_t d = (p.u - u) * (p.u - u) + (p.v - v) * (p.v - v);

			if(d < best) {
				best = d;
				nearest = p.position;
			}
		}

		return nearest;
	};
}

template<class Drawable>
bool checkSteps(const Drawable&) {
	return true;
}

template<class Drawable>
bool writeSteps(osgDB::OutputStream& os, const Drawable& drawable) {
	os << drawable.getStepsU() << drawable.getStepsV() << std::endl;

	return true;
}

template<class Drawable>
bool readSteps(osgDB::InputStream& is, Drawable& drawable) {
	unsigned int u = 0, v = 0;

	is >> u >> v;

	if(is.getException()) return false;

	if(u == 0 || v == 0) {
		is.throwException(std::string(drawable.className()) + " '" + drawable.getName() + "': mesh steps " + std::to_string(u) + " x " + std::to_string(v) +
			": at least one step each way");
		return false;
	}

	drawable.setStepsU(u);
	drawable.setStepsV(v);

	return true;
}

template<class Drawable>
bool checkMesh(const Drawable& drawable) {
	return bool(drawable.getPositionCallback());
}

template<class Drawable>
bool writeMesh(osgDB::OutputStream& os, const Drawable& drawable) {
	const std::vector<MeshPoint> points = drawable.isCompiled() ? recordMesh(drawable) : std::vector<MeshPoint>{};

	OSG_NOTICE << drawable.className() << " '" << drawable.getName() << "': its PositionCallback is code, which the scene file cannot hold; its mesh is saved as "
			   << points.size() << " positions" << std::endl;

	os << static_cast<unsigned int>(points.size()) << os.BEGIN_BRACKET << std::endl;

	for(const MeshPoint& p : points) {
		for(const float f : {p.u, p.v, p.position.x(), p.position.y(), p.position.z()}) osgSlug::serializers::writeExact(os, f);

		os << std::endl;
	}

	os << os.END_BRACKET << std::endl;

	return true;
}

template<class Drawable>
bool readMesh(osgDB::InputStream& is, Drawable& drawable) {
	unsigned int count = 0;
	std::vector<MeshPoint> points;

	is >> count >> is.BEGIN_BRACKET;

	for(unsigned int i = 0; i < count && !is.getException(); i++) {
		MeshPoint p{};

		for(float* f : {&p.u, &p.v, &p.position.x(), &p.position.y(), &p.position.z()}) *f = osgSlug::serializers::readExact(is);

		points.push_back(p);
	}

	is >> is.END_BRACKET;

	if(is.getException()) return false;

	if(points.empty()) return true;

	drawable.setPositionCallback(savedMesh(std::move(points), drawable.getName()));

	return true;
}

} // namespace

// Each wrapper in a namespace of its own: the macro declares MyClass where it stands.
namespace ssbo {
REGISTER_OBJECT_WRAPPER(osgSlug_SSBOSubdividedDrawable, new osgSlug::SSBOSubdividedDrawable, osgSlug::SSBOSubdividedDrawable,
	"osg::Object osg::Node osg::Drawable osgSlug::SSBOSubdividedDrawable") {
	osgSlug::serializers::addShapeDrawableFields(wrapper, [](osgDB::ObjectWrapper* wrapper) {
		ADD_USER_SERIALIZER(Steps);
		ADD_USER_SERIALIZER(Mesh);
	});
}
} // namespace ssbo

namespace gl3 {
REGISTER_OBJECT_WRAPPER(osgSlug_GL3SubdividedDrawable, new osgSlug::GL3SubdividedDrawable, osgSlug::GL3SubdividedDrawable,
	"osg::Object osg::Node osg::Drawable osgSlug::GL3SubdividedDrawable") {
	osgSlug::serializers::addShapeDrawableFields(wrapper, [](osgDB::ObjectWrapper* wrapper) {
		ADD_USER_SERIALIZER(Steps);
		ADD_USER_SERIALIZER(Mesh);
	});
}
} // namespace gl3
