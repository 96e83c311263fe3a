/* DXUtil.h - the DirectX 8.1 SDK spelling of dxutil.h. */
#include "dxutil.h"
