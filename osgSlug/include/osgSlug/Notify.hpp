#pragma once

// slughorn's diagnostics through OSG's notify levels, so that they show where an OSG application's
// other messages do (OSG_NOTIFY_LEVEL, osg::setNotifyHandler): pass osgSlug::notify wherever a
// slughorn::LogCallback is taken (slughorn::serial::read, LoadConfig::log).

#include <string>

namespace osgSlug {

// LOG_WARN and above as osg::WARN, LOG_NOTICE as osg::NOTICE, the rest as osg::INFO.
void notify(int level, const std::string& message);

} // namespace osgSlug
