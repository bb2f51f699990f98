#pragma once

// The slughorn core: every type a backend or renderer needs, no GL.

#include "atlas.hpp"
#include "color.hpp"
#include "composite_shape.hpp"
#include "curve.hpp"
#include "font_metrics.hpp"
#include "grid_frame.hpp"
#include "gradient.hpp"
#include "key.hpp"
#include "layer.hpp"
#include "log.hpp"
#include "matrix.hpp"
#include "quad.hpp"
#include "ray_walk.hpp"
#include "scalar.hpp"
#include "shape.hpp"
#include "transform.hpp"
