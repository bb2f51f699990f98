// The FreeType backend compiled into the library (see slughorn/freetype.hpp).
#define SLUGHORN_FREETYPE_IMPLEMENTATION
#include "slughorn/freetype.hpp"
