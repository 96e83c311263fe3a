/* D3DX8Math.h - the DirectX SDK spelling of d3dx8math.h. */
#include <d3dx_compat/d3dx8math.h>
