// The opt-in D3DX9 spelling: with D3DX_COMPAT_D3DX9_NAMES defined before the
// header, D3DXMatrixDeterminant is D3DXMatrixfDeterminant (without it the D3DX9
// name is not declared at all; every other test file compiles without it).
#define D3DX_COMPAT_D3DX9_NAMES
#include <d3dx8math.h>

#include <gtest/gtest.h>

TEST(D3DX9Names, DeterminantSpellingMapsToDX8Function)
{
    const D3DXMATRIX m(2, 0, 0, 0, 0, 3, 0, 0, 0, 0, 4, 0, 1, 2, 3, 1);
    EXPECT_EQ(D3DXMatrixDeterminant(&m), 24.0f);
    EXPECT_EQ(D3DXMatrixDeterminant(&m), D3DXMatrixfDeterminant(&m));
}
