// Internal scalar helpers shared by the math sources. They keep native D3DX
// order of operations while working on plain floats in registers (copying
// D3DX structs through memory caused store-forwarding stalls; see
// docs/bench-math.md).
#ifndef D3DX_COMPAT_SRC_MATH_INTERNAL_H
#define D3DX_COMPAT_SRC_MATH_INTERNAL_H

#include <math.h>

namespace d3dx_compat {
namespace math_detail {

// D3DXVec3Normalize on scalars: divide by the length; zero stays zero.
inline void normalize3(float &x, float &y, float &z)
{
    const float len = sqrtf(x * x + y * y + z * z);
    if (len == 0.0f) {
        x = y = z = 0.0f;
        return;
    }
    x = x / len;
    y = y / len;
    z = z / len;
}

// D3DXVec3Cross on scalars: o = a x b.
inline void cross3(float ax, float ay, float az, float bx, float by, float bz, float &ox, float &oy, float &oz)
{
    ox = ay * bz - az * by;
    oy = az * bx - ax * bz;
    oz = ax * by - ay * bx;
}

} // namespace math_detail
} // namespace d3dx_compat

#endif
