/* D3DApp.h - the DirectX 8.1 SDK spelling of d3dapp.h. */
#include "d3dapp.h"
