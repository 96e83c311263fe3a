/* D3D8.h - the DirectX SDK spelling of d3d8.h. */
#include <d3dx_compat/d3d8.h>
