#pragma once
// GL counts image rows from the bottom (glTexImage2D's first row is t = 0, glReadPixels's
// first row is window y = 0); the render interface counts them from the top. The driver
// converts at the edges, on upload and on readback, and renders in GL's own convention.
//
// Why not render upside down instead (negate clip-space y and flip the front face, as
// ANGLE does for D3D): then every pass's output would sit flipped in texture memory, so
// every shader that samples a rendered texture by coordinate or gl_FragCoord would need
// to agree, and the pictures would differ from GL's by rounding at the edges. Reversing
// rows in the copies the CPU sees keeps the GPU's memory exactly as GL makes it.
#include "common/RowOrder.h"

namespace rtgi::gl {
using backends::reverseRows;
using backends::rowsReversed;
} // namespace rtgi::gl
