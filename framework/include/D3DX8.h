/* D3DX8.h - the DirectX SDK spelling of d3dx8.h. */
#include <d3dx_compat/d3dx8.h>
