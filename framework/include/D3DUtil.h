/* D3DUtil.h - the DirectX 8.1 SDK spelling of d3dutil.h. */
#include "d3dutil.h"
