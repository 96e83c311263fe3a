/* d3d8types.h - Direct3D 8 types, as the DirectX 8.1 SDK names and lays them out.
 * Public header: compiles as C++11. Matrices are D3D style: row-major memory
 * m[row][col] (_11.._44), row vectors, v' = v * M, translation in row 3.
 */
#ifndef D3DX_COMPAT_D3D8TYPES_H
#define D3DX_COMPAT_D3D8TYPES_H

#include "d3dx_compat_win32.h"

#ifndef D3DCOLOR_DEFINED
typedef DWORD D3DCOLOR;
#define D3DCOLOR_DEFINED
#endif

#ifndef D3DVECTOR_DEFINED
typedef struct _D3DVECTOR {
    float x;
    float y;
    float z;
} D3DVECTOR;
#define D3DVECTOR_DEFINED
#endif

#ifndef D3DMATRIX_DEFINED
typedef struct _D3DMATRIX {
    union {
        struct {
            float _11, _12, _13, _14;
            float _21, _22, _23, _24;
            float _31, _32, _33, _34;
            float _41, _42, _43, _44;
        };
        float m[4][4];
    };
} D3DMATRIX;
#define D3DMATRIX_DEFINED
#endif

typedef struct _D3DVIEWPORT8 {
    DWORD X;
    DWORD Y;
    DWORD Width;
    DWORD Height;
    float MinZ;
    float MaxZ;
} D3DVIEWPORT8;

/* --- device types below (enums, descriptors, formats) --- */

#endif /* D3DX_COMPAT_D3D8TYPES_H */
