/* D3DFile.h - the DirectX 8.1 SDK spelling of d3dfile.h. */
#include "d3dfile.h"
