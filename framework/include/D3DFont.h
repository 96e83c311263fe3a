/* D3DFont.h - the DirectX 8.1 SDK spelling of d3dfont.h. */
#include "d3dfont.h"
