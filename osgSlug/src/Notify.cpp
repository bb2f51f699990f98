#include "osgSlug/Notify.hpp"

#include <osg/Notify>
#include <slughorn/log.hpp>

namespace osgSlug {

void notify(int level, const std::string& message) {
	const osg::NotifySeverity severity = level >= slughorn::LOG_WARN ? osg::WARN : level == slughorn::LOG_NOTICE ? osg::NOTICE : osg::INFO;

	OSG_NOTIFY(severity) << message << std::endl;
}

} // namespace osgSlug
