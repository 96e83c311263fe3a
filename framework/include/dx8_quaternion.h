/* dx8_quaternion.h - D3DXQUATERNION for the framework's public headers until
 * d3dx8math.h declares it. The members are the SDK's (x, y, z, w), so code
 * written against either compiles unchanged.
 * Public header: compiles as C++11.
 */
#ifndef D3DX_COMPAT_DX8_QUATERNION_H
#define D3DX_COMPAT_DX8_QUATERNION_H

#include <d3dx_compat/d3dx8math.h>

#ifndef D3DX_COMPAT_HAS_D3DXQUATERNION
#define D3DX_COMPAT_HAS_D3DXQUATERNION 1
typedef struct D3DXQUATERNION {
    D3DXQUATERNION() {}
    D3DXQUATERNION(FLOAT fx, FLOAT fy, FLOAT fz, FLOAT fw) : x(fx), y(fy), z(fz), w(fw) {}
    FLOAT x, y, z, w;
} D3DXQUATERNION, *LPD3DXQUATERNION;
#endif

#endif /* D3DX_COMPAT_DX8_QUATERNION_H */
