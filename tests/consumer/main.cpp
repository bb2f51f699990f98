// Smallest useful program against an installed slughorn: pack one triangle.
#include <slughorn/slughorn.hpp>

int main()
{
    using namespace slughorn::literals;
    slughorn::Atlas atlas(64);
    slughorn::Atlas::ShapeInfo info;
    // Curve{x1, y1, x2, y2, x3, y3}: three straight quadratics forming a triangle.
    info.curves = {{0_cv, 0_cv, 0.5_cv, 0_cv, 1_cv, 0_cv},
                   {1_cv, 0_cv, 0.5_cv, 0.5_cv, 0_cv, 1_cv},
                   {0_cv, 1_cv, 0_cv, 0.5_cv, 0_cv, 0_cv}};
    (void)atlas.addShape("tri", info); // std::optional<slughorn::Transform>
    const auto& tex = atlas.build();
    const bool ok = atlas.is_built() && !tex.curveTexture.bytes.empty() && atlas.getShape("tri") != nullptr;
    return ok ? 0 : 1;
}
