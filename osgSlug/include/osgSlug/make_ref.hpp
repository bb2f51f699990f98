#pragma once

#include <utility>

#include <osg/ref_ptr>

// osgx::make_ref<T>(args...): std::make_shared's spelling for osg::ref_ptr.
namespace osgx {

template<class T, class... Args>
osg::ref_ptr<T> make_ref(Args&&... args) {
	return osg::ref_ptr<T>(new T(std::forward<Args>(args)...));
}

} // namespace osgx
