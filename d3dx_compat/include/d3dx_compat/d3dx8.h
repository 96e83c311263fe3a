/* d3dx8.h - the D3DX8 umbrella header: D3D8, D3DX math, core, texture files,
 * meshes and shapes. */
#ifndef D3DX_COMPAT_D3DX8_H
#define D3DX_COMPAT_D3DX8_H

#include "d3d8.h"
#include "d3dx8core.h"
#include "d3dx8math.h"
#include "d3dx8mesh.h"
#include "d3dx8shape.h"
#include "d3dx8tex.h"

#endif /* D3DX_COMPAT_D3DX8_H */
