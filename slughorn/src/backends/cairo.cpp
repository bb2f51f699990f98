// The Cairo backend compiled into the library (see slughorn/cairo.hpp).
#define SLUGHORN_CAIRO_IMPLEMENTATION
#include "slughorn/cairo.hpp"
