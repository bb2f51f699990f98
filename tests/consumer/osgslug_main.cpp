// Smallest useful program against an installed osgSlug: a one-shape drawable, compiled.
#include <osgSlug/SSBOShapeDrawable.hpp>

int main()
{
    using namespace slughorn::literals;
    osg::ref_ptr<osgSlug::Atlas> atlas = new osgSlug::Atlas(64);
    slughorn::Atlas::ShapeInfo info;
    info.curves = {{0_cv, 0_cv, 0.5_cv, 0_cv, 1_cv, 0_cv},
                   {1_cv, 0_cv, 0.5_cv, 0.5_cv, 0_cv, 1_cv},
                   {0_cv, 1_cv, 0_cv, 0.5_cv, 0_cv, 0_cv}};
    (void)atlas->addShape("tri", info);
    atlas->build();
    atlas->packTextures();
    osg::ref_ptr<osgSlug::SSBOShapeDrawable> drawable =
        new osgSlug::SSBOShapeDrawable(atlas.get(), osgSlug::ShapeDrawable::compositeFor(*atlas, "tri"));
    drawable->compile();
    drawable->getOrCreateStateSet()->merge(*atlas->createDefaultStateSet());
    return drawable->getBoundingBox().valid() && drawable->getLayerBuffer().size() == 1 ? 0 : 1;
}
