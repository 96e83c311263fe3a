// framework_util_test.cpp - D3DUtil_*, CD3DArcBall, CD3DCamera, DXUtil_*, the
// Win32 subset, and CD3DFont / D3DUtil_SetColorKey on a device.
#include "D3DApp.h"
#include "D3DFont.h"
#include "D3DUtil.h"
#include "DXUtil.h"
#include <windows.h>

#include "framework_internal.h"
#include "framework_test_support.h"

#include <d3dx_compat/headless.h>

#include <gtest/gtest.h>

#include <cmath>

namespace {

const float kEps = 1e-6f;

void expect_matrix_near(const D3DXMATRIX &a, const D3DXMATRIX &b, float eps)
{
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) EXPECT_NEAR(a.m[r][c], b.m[r][c], eps) << "m[" << r << "][" << c << "]";
}

TEST(D3DUtil, InitMaterialFillsDiffuseAndAmbient)
{
    D3DMATERIAL8 m;
    std::memset(&m, 0x55, sizeof m);
    D3DUtil_InitMaterial(m, 0.25f, 0.5f, 0.75f, 0.125f);
    EXPECT_EQ(m.Diffuse.r, 0.25f);
    EXPECT_EQ(m.Ambient.g, 0.5f);
    EXPECT_EQ(m.Diffuse.b, 0.75f);
    EXPECT_EQ(m.Ambient.a, 0.125f);
    EXPECT_EQ(m.Specular.r, 0.0f);
    EXPECT_EQ(m.Emissive.g, 0.0f);
    EXPECT_EQ(m.Power, 0.0f);
    D3DUtil_InitMaterial(m);
    EXPECT_EQ(m.Diffuse.r, 0.0f);
    EXPECT_EQ(m.Diffuse.a, 1.0f);
}

TEST(D3DUtil, InitLightNormalisesTheDirection)
{
    D3DLIGHT8 l;
    D3DUtil_InitLight(l, D3DLIGHT_DIRECTIONAL, 3.0f, 0.0f, -4.0f);
    EXPECT_EQ(l.Type, D3DLIGHT_DIRECTIONAL);
    EXPECT_NEAR(l.Direction.x, 0.6f, kEps);
    EXPECT_NEAR(l.Direction.y, 0.0f, kEps);
    EXPECT_NEAR(l.Direction.z, -0.8f, kEps);
    EXPECT_EQ(l.Position.x, 3.0f);
    EXPECT_EQ(l.Position.z, -4.0f);
    EXPECT_EQ(l.Diffuse.r, 1.0f);
    EXPECT_EQ(l.Diffuse.b, 1.0f);
    EXPECT_EQ(l.Specular.r, 0.0f);
    EXPECT_EQ(l.Range, 1000.0f);
    EXPECT_EQ(l.Attenuation0, 0.0f);
}

// Each cube face's view matrix takes its look direction to +z and its up
// vector to +y (checked by transforming, not by comparing with LookAtLH).
TEST(D3DUtil, CubeMapViewMatricesLookDownEachAxis)
{
    const struct {
        DWORD face;
        D3DXVECTOR3 look, up;
    } faces[] = {{D3DCUBEMAP_FACE_POSITIVE_X, {1, 0, 0}, {0, 1, 0}},  {D3DCUBEMAP_FACE_NEGATIVE_X, {-1, 0, 0}, {0, 1, 0}},
                 {D3DCUBEMAP_FACE_POSITIVE_Y, {0, 1, 0}, {0, 0, -1}}, {D3DCUBEMAP_FACE_NEGATIVE_Y, {0, -1, 0}, {0, 0, 1}},
                 {D3DCUBEMAP_FACE_POSITIVE_Z, {0, 0, 1}, {0, 1, 0}},  {D3DCUBEMAP_FACE_NEGATIVE_Z, {0, 0, -1}, {0, 1, 0}}};
    for (const auto &f : faces) {
        const D3DXMATRIX m = D3DUtil_GetCubeMapViewMatrix(f.face);
        D3DXVECTOR3 l, u;
        D3DXVec3TransformNormal(&l, &f.look, &m);
        D3DXVec3TransformNormal(&u, &f.up, &m);
        EXPECT_NEAR(l.x, 0, kEps) << f.face;
        EXPECT_NEAR(l.y, 0, kEps) << f.face;
        EXPECT_NEAR(l.z, 1, kEps) << f.face;
        EXPECT_NEAR(u.x, 0, kEps) << f.face;
        EXPECT_NEAR(u.y, 1, kEps) << f.face;
        EXPECT_NEAR(u.z, 0, kEps) << f.face;
        EXPECT_NEAR(m._41, 0, kEps); // eye at the origin
    }
}

// Cursor at (150, 50) of a 200 x 100 window: sx = 0.5, sy = 0 -> p1 = (0.5, 0,
// sqrt(0.75)), p2 = (0, 0, 1); axis p1 x p2 = -y; t = |p2 - p1| / 2 = sin 15
// deg; the SDK rotates by asin(t) = 15 deg: q = (0, -sin 7.5, 0, cos 7.5).
// Mutation caught: rotating by 2 asin(t), the true angle between p1 and p2.
TEST(D3DUtil, RotationFromCursor)
{
    d3dx_compat_framework::set_window_size(200, 100);
    HWND w = d3dx_compat_framework::window_handle();
    SetCursorPos(150, 50);
    D3DXQUATERNION q = D3DUtil_GetRotationFromCursor(w);
    const double half = 7.5 * 3.14159265358979 / 180.0;
    EXPECT_NEAR(q.x, 0.0f, kEps);
    EXPECT_NEAR(q.y, -std::sin(half), 1e-6);
    EXPECT_NEAR(q.z, 0.0f, kEps);
    EXPECT_NEAR(q.w, std::cos(half), 1e-6);
    // Outside the sphere: the hyperbola z = r^2 / (2 d). Cursor (200, 100): sx = sy = 1,
    // d = sqrt 2, z = 1 / (2 sqrt 2); axis (1, -1, 0) / sqrt 2.
    SetCursorPos(200, 100);
    q = D3DUtil_GetRotationFromCursor(w);
    const double z = 1.0 / (2.0 * std::sqrt(2.0));
    const double t = std::sqrt(1.0 + 1.0 + (1.0 - z) * (1.0 - z)) / 2.0;
    const double angle = std::asin(std::min(t, 1.0));
    EXPECT_NEAR(q.x, std::sin(angle / 2) / std::sqrt(2.0), 1e-6);
    EXPECT_NEAR(q.y, -std::sin(angle / 2) / std::sqrt(2.0), 1e-6);
    EXPECT_NEAR(q.w, std::cos(angle / 2), 1e-6);
    // At the centre: identity.
    SetCursorPos(100, 50);
    q = D3DUtil_GetRotationFromCursor(w);
    EXPECT_EQ(q.w, 1.0f);
    EXPECT_EQ(q.y, 0.0f);
    // Not the framework's window: identity, no division by zero.
    q = D3DUtil_GetRotationFromCursor(NULL);
    EXPECT_EQ(q.w, 1.0f);
}

TEST(D3DUtil, AxisToAxisQuaternions)
{
    const D3DXVECTOR3 from(0, 0, 2), to(0, 3, 0);
    D3DXQUATERNION q;
    EXPECT_EQ(D3DXQuaternionAxisToAxis(&q, &from, &to), &q);
    // 90 deg about from x to = -x: (-sin 45, 0, 0, cos 45).
    EXPECT_NEAR(q.x, -std::sqrt(0.5f), kEps);
    EXPECT_NEAR(q.y, 0, kEps);
    EXPECT_NEAR(q.w, std::sqrt(0.5f), kEps);
    const D3DXVECTOR3 a(1, 0, 0), b(0, 1, 0);
    D3DXQuaternionUnitAxisToUnitAxis2(&q, &a, &b);
    EXPECT_EQ(q.z, 1.0f); // (a x b, a . b): twice the angle, not normalised
    EXPECT_EQ(q.w, 0.0f);
}

// Dragging from the centre of a 200 x 200 arcball to (150, 100) rotates the
// ball point (0, 0, 1) onto (-0.5, 0, sqrt 0.75): RotationY(-30 deg). A second
// drag down to (100, 150) adds RotationX(-30 deg) after it: the composition
// order of the arcball's quaternion product is checked against D3DX matrices
// (a product in the other order differs). Mutation caught: m_qNow = q * m_qDown.
TEST(CD3DArcBall, DragsRotateAndCompose)
{
    CD3DArcBall ball;
    ball.SetWindow(200, 200, 1.0f);
    HWND w = NULL;
    EXPECT_EQ(ball.HandleMouseMessages(w, WM_LBUTTONDOWN, MK_LBUTTON, MAKELPARAM(100, 100)), TRUE);
    EXPECT_TRUE(ball.IsBeingDragged());
    ball.HandleMouseMessages(w, WM_MOUSEMOVE, MK_LBUTTON, MAKELPARAM(150, 100));
    D3DXMATRIX ry;
    D3DXMatrixRotationY(&ry, -D3DX_PI / 6);
    expect_matrix_near(*ball.GetRotationMatrix(), ry, 1e-5f);
    expect_matrix_near(*ball.GetRotationDeltaMatrix(), ry, 1e-5f);
    D3DXVECTOR3 p, down(0, 0, 1);
    D3DXVec3TransformNormal(&p, &down, ball.GetRotationMatrix());
    EXPECT_NEAR(p.x, -0.5f, 1e-5f);
    EXPECT_NEAR(p.z, std::sqrt(0.75f), 1e-5f);
    ball.HandleMouseMessages(w, WM_LBUTTONUP, 0, MAKELPARAM(150, 100));
    EXPECT_FALSE(ball.IsBeingDragged());

    ball.HandleMouseMessages(w, WM_LBUTTONDOWN, MK_LBUTTON, MAKELPARAM(100, 100));
    ball.HandleMouseMessages(w, WM_MOUSEMOVE, MK_LBUTTON, MAKELPARAM(100, 150));
    D3DXMATRIX rx, expected, other;
    D3DXMatrixRotationX(&rx, -D3DX_PI / 6);
    D3DXMatrixMultiply(&expected, &ry, &rx);
    expect_matrix_near(*ball.GetRotationMatrix(), expected, 1e-5f);
    expect_matrix_near(*ball.GetRotationDeltaMatrix(), rx, 1e-5f);
    D3DXMatrixMultiply(&other, &rx, &ry);
    EXPECT_GT(std::fabs(other._13 - expected._13) + std::fabs(other._31 - expected._31), 0.1f);
    const D3DXQUATERNION &q = ball.GetRotationQuat();
    EXPECT_NEAR(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w, 1.0f, 1e-5f);

    // Right-handed flips both screen axes: the same drag turns the other way.
    CD3DArcBall rh;
    rh.SetWindow(200, 200, 1.0f);
    rh.SetRightHanded(TRUE);
    rh.HandleMouseMessages(w, WM_LBUTTONDOWN, MK_LBUTTON, MAKELPARAM(100, 100));
    rh.HandleMouseMessages(w, WM_MOUSEMOVE, MK_LBUTTON, MAKELPARAM(150, 100));
    D3DXMatrixRotationY(&ry, D3DX_PI / 6);
    expect_matrix_near(*rh.GetRotationMatrix(), ry, 1e-5f);
}

// Right button: x/y translation by twice the drag over the window size (times
// the SetRadius radius); middle button: z by five times the vertical drag.
TEST(CD3DArcBall, RightAndMiddleButtonsTranslate)
{
    CD3DArcBall ball;
    ball.SetWindow(200, 200, 1.0f);
    ball.SetRadius(2.0f);
    ball.HandleMouseMessages(NULL, WM_RBUTTONDOWN, MK_RBUTTON, MAKELPARAM(100, 100));
    ball.HandleMouseMessages(NULL, WM_MOUSEMOVE, MK_RBUTTON, MAKELPARAM(120, 90));
    EXPECT_NEAR(ball.GetTranslationMatrix()->_41, 0.4f, kEps); // -2 * (100-120) * 2 / 200
    EXPECT_NEAR(ball.GetTranslationMatrix()->_42, 0.2f, kEps); //  2 * (100-90) * 2 / 200
    EXPECT_NEAR(ball.GetTranslationDeltaMatrix()->_41, 0.4f, kEps);
    ball.HandleMouseMessages(NULL, WM_MBUTTONDOWN, MK_MBUTTON, MAKELPARAM(0, 100));
    ball.HandleMouseMessages(NULL, WM_MOUSEMOVE, MK_MBUTTON, MAKELPARAM(0, 110));
    EXPECT_NEAR(ball.GetTranslationMatrix()->_43, -0.5f, kEps); // 5 * (100-110) * 2 / 200
    EXPECT_NEAR(ball.GetTranslationMatrix()->_41, 0.4f, kEps);
    expect_matrix_near(*ball.GetRotationMatrix(), D3DXMATRIX(1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1), 0);
    EXPECT_EQ(ball.HandleMouseMessages(NULL, WM_KEYDOWN, 0, 0), FALSE);
}

TEST(CD3DCamera, ViewBillboardAndProjection)
{
    CD3DCamera cam;
    cam.SetViewParams(D3DXVECTOR3(0, 0, -5), D3DXVECTOR3(0, 0, 5), D3DXVECTOR3(0, 1, 0));
    EXPECT_NEAR(cam.GetViewDir().z, 1.0f, kEps);
    EXPECT_NEAR(cam.GetCross().x, -1.0f, kEps); // view x up = (0,0,1) x (0,1,0)
    D3DXMATRIX v = cam.GetViewMatrix();
    EXPECT_NEAR(v._43, 5.0f, kEps);
    D3DXMATRIX b = cam.GetBillboardMatrix();
    EXPECT_EQ(b._41, 0.0f);
    EXPECT_EQ(b._43, 0.0f);
    D3DXMATRIX prod;
    D3DXMatrixMultiply(&prod, &b, &v);
    expect_matrix_near(prod, D3DXMATRIX(1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 5, 1), 1e-6f);
    cam.SetProjParams(D3DX_PI / 2, 2.0f, 1.0f, 11.0f);
    const D3DXMATRIX p = cam.GetProjMatrix();
    EXPECT_NEAR(p._22, 1.0f, kEps);    // cot(45 deg)
    EXPECT_NEAR(p._11, 0.5f, kEps);    // / aspect
    EXPECT_NEAR(p._33, 1.1f, 1e-6f);   // far / (far - near)
    EXPECT_NEAR(p._43, -1.1f, 1e-6f);
}

TEST(DXUtil, FindMediaFileSearchesCwdThenMediaPath)
{
    fwtest::TempDir tmp;
    { std::ofstream(tmp.path + "/m.bmp") << "x"; }
    TCHAR path[MAX_PATH];
    const std::string abs = tmp.path + "/m.bmp";
    EXPECT_EQ(DXUtil_FindMediaFile(path, abs.c_str()), S_OK);
    EXPECT_EQ(std::string(path), abs);
    ::setenv("D3DX_COMPAT_MEDIA_PATH", tmp.path.c_str(), 1);
    EXPECT_EQ(std::string(DXUtil_GetDXSDKMediaPath()), tmp.path + "/");
    EXPECT_EQ(DXUtil_FindMediaFile(path, "m.bmp"), S_OK);
    EXPECT_EQ(std::string(path), abs);
    EXPECT_EQ(DXUtil_FindMediaFile(path, "absent.bmp"), E_FAIL);
    EXPECT_EQ(std::string(path), "absent.bmp");
    EXPECT_EQ(d3dx_compat_framework::missing_media(), "absent.bmp");
    // A directory is not a media file.
    ::mkdir((tmp.path + "/dir.bmp").c_str(), 0777);
    EXPECT_EQ(DXUtil_FindMediaFile(path, "dir.bmp"), E_FAIL);
    EXPECT_EQ(DXUtil_FindMediaFile(NULL, "m.bmp"), E_INVALIDARG);
    ::unsetenv("D3DX_COMPAT_MEDIA_PATH");
    EXPECT_EQ(std::string(DXUtil_GetDXSDKMediaPath()), "");
}

TEST(DXUtil, TimerStopsAdvancesAndResets)
{
    DXUtil_Timer(TIMER_RESET);
    DXUtil_Timer(TIMER_STOP);
    const FLOAT t0 = DXUtil_Timer(TIMER_GETAPPTIME);
    Sleep(5);
    EXPECT_EQ(DXUtil_Timer(TIMER_GETAPPTIME), t0); // stopped
    DXUtil_Timer(TIMER_ADVANCE);
    EXPECT_NEAR(DXUtil_Timer(TIMER_GETAPPTIME) - t0, 0.1f, 1e-4f);
    DXUtil_Timer(TIMER_START);
    Sleep(5);
    EXPECT_GT(DXUtil_Timer(TIMER_GETAPPTIME), t0 + 0.1f);
    DXUtil_Timer(TIMER_RESET);
    EXPECT_LT(DXUtil_Timer(TIMER_GETAPPTIME), 0.05f);
    EXPECT_EQ(DXUtil_Timer(static_cast<TIMER_COMMAND>(99)), -1.0f);
    EXPECT_GT(DXUtil_Timer(TIMER_GETABSOLUTETIME), 0.0f);
}

TEST(DXUtil, StringConversionsTerminateAndTruncate)
{
    WCHAR w[8];
    DXUtil_ConvertAnsiStringToWide(w, "abc");
    EXPECT_EQ(std::wstring(w), L"abc");
    DXUtil_ConvertAnsiStringToWide(w, "abcdef", 3);
    EXPECT_EQ(std::wstring(w), L"ab");
    CHAR a[8];
    DXUtil_ConvertWideStringToAnsi(a, L"xyz");
    EXPECT_STREQ(a, "xyz");
    DXUtil_ConvertWideStringToAnsi(a, L"xyzw", 2);
    EXPECT_STREQ(a, "x");
    TCHAR t[8];
    DXUtil_ConvertGenericStringToAnsi(a, "gen", 8);
    EXPECT_STREQ(a, "gen");
    DXUtil_ConvertWideStringToGeneric(t, L"wide", 3);
    EXPECT_STREQ(t, "wi");
    DXUtil_ConvertAnsiStringToGeneric(t, "toolongforit", 4);
    EXPECT_STREQ(t, "too");
    DXUtil_ConvertGenericStringToWide(w, "g");
    EXPECT_EQ(std::wstring(w), L"g");
    DXUtil_ConvertAnsiStringToWide(NULL, "x"); // no crash
}

TEST(Win32, HeadlessEquivalents)
{
    TCHAR b[4];
    lstrcpyn(b, _T("hello"), 4);
    EXPECT_STREQ(b, "hel");
    EXPECT_EQ(lstrlen(_T("abc")), 3);
    EXPECT_EQ(MessageBox(NULL, _T("text"), _T("caption"), MB_OK), IDOK);
    EXPECT_EQ(MessageBox(NULL, _T("q"), _T("c"), MB_YESNO), IDYES);
    EXPECT_EQ(MessageBox(NULL, _T("q"), _T("c"), MB_YESNO | MB_DEFBUTTON2), IDNO);
    EXPECT_EQ(GetFocus(), (HWND)NULL);
    LARGE_INTEGER f, c0, c1;
    EXPECT_TRUE(QueryPerformanceFrequency(&f));
    EXPECT_EQ(f.QuadPart, 1000000000LL);
    QueryPerformanceCounter(&c0);
    const DWORD t0 = timeGetTime();
    Sleep(3);
    QueryPerformanceCounter(&c1);
    EXPECT_GE(c1.QuadPart - c0.QuadPart, 3000000LL);
    EXPECT_GE(timeGetTime() - t0, 3u);
    TCHAR s[32];
    _stprintf(s, _T("%d-%s"), 7, _T("x"));
    EXPECT_STREQ(s, "7-x");
    _tcscpy(s, _T("abc"));
    EXPECT_EQ(_tcsicmp(s, _T("ABC")), 0);
    EXPECT_EQ(LOWORD(0x12345678), 0x5678);
    EXPECT_EQ(HIWORD(0x12345678), 0x1234);
    EXPECT_EQ(GET_X_LPARAM(MAKELPARAM(-3, 7)), -3);
    EXPECT_EQ(GET_Y_LPARAM(MAKELPARAM(-3, 7)), 7);
    d3dx_compat_framework::set_window_size(40, 30);
    RECT rc;
    EXPECT_TRUE(GetClientRect(d3dx_compat_framework::window_handle(), &rc));
    EXPECT_EQ(rc.right, 40);
    EXPECT_EQ(rc.bottom, 30);
    EXPECT_FALSE(GetClientRect(NULL, &rc));
}

// ---- on a device ----

class DeviceTest : public ::testing::Test
{
protected:
    IDirect3D8 *d3d = nullptr;
    IDirect3DDevice8 *dev = nullptr;
    void SetUp() override
    {
        d3d = Direct3DCreate8(D3D_SDK_VERSION);
        ASSERT_NE(d3d, nullptr);
        D3DPRESENT_PARAMETERS pp = {};
        pp.BackBufferWidth = 64;
        pp.BackBufferHeight = 32;
        pp.BackBufferFormat = D3DFMT_X8R8G8B8;
        pp.SwapEffect = D3DSWAPEFFECT_DISCARD;
        pp.Windowed = TRUE;
        if (FAILED(d3d->CreateDevice(D3DADAPTER_DEFAULT, D3DDEVTYPE_HAL, NULL, D3DCREATE_SOFTWARE_VERTEXPROCESSING, &pp,
                                     &dev)))
            GTEST_SKIP() << "no device: " << D3DXCompatGetLastError();
    }
    void TearDown() override
    {
        SAFE_RELEASE(dev);
        SAFE_RELEASE(d3d);
    }
};

// Texels whose RGB is the key's become 0x00000000, the others keep their alpha.
TEST_F(DeviceTest, SetColorKeyClearsMatchingTexels)
{
    IDirect3DTexture8 *t = nullptr;
    ASSERT_EQ(dev->CreateTexture(4, 1, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &t), D3D_OK);
    D3DLOCKED_RECT lr;
    ASSERT_EQ(t->LockRect(0, &lr, NULL, 0), D3D_OK);
    DWORD *p = static_cast<DWORD *>(lr.pBits);
    p[0] = 0xff00ff00;
    p[1] = 0x80ff0000;
    p[2] = 0x7f00ff00;
    p[3] = 0xff00fe00;
    t->UnlockRect(0);
    EXPECT_EQ(D3DUtil_SetColorKey(t, 0xff00ff00), D3D_OK);
    ASSERT_EQ(t->LockRect(0, &lr, NULL, D3DLOCK_READONLY), D3D_OK);
    p = static_cast<DWORD *>(lr.pBits);
    EXPECT_EQ(p[0], 0x00000000u);
    EXPECT_EQ(p[1], 0x80ff0000u);
    EXPECT_EQ(p[2], 0x00000000u);
    EXPECT_EQ(p[3], 0xff00fe00u);
    t->UnlockRect(0);
    t->Release();
    EXPECT_EQ(D3DUtil_SetColorKey(NULL, 0), E_INVALIDARG);
}

// GetTextExtent from the rasterised glyphs: 'W' is wider than 'i', a second
// line doubles the height, twice the text twice the width; a bold font is
// wider; unknown characters measure nothing.
TEST_F(DeviceTest, FontTextExtent)
{
    CD3DFont font(_T("Arial"), 12);
    SIZE s;
    EXPECT_EQ(font.GetTextExtent(_T("x"), &s), E_FAIL); // before InitDeviceObjects
    ASSERT_EQ(font.InitDeviceObjects(dev), S_OK);
    ASSERT_EQ(font.RestoreDeviceObjects(), S_OK);
    SIZE w, i, ww, two, none;
    ASSERT_EQ(font.GetTextExtent(_T("W"), &w), S_OK);
    font.GetTextExtent(_T("i"), &i);
    font.GetTextExtent(_T("WW"), &ww);
    font.GetTextExtent(_T("W\nW"), &two);
    font.GetTextExtent(_T("\x01\x7f"), &none);
    EXPECT_GT(w.cx, i.cx);
    EXPECT_EQ(ww.cx, 2 * w.cx);
    EXPECT_EQ(two.cx, w.cx);
    EXPECT_EQ(two.cy, 2 * w.cy);
    EXPECT_EQ(none.cx, 0);
    EXPECT_GE(w.cy, 16); // 12 pt = 16 px em at 96 dpi
    EXPECT_LE(w.cy, 24);
    CD3DFont bold(_T("Arial"), 12, D3DFONT_BOLD);
    ASSERT_EQ(bold.InitDeviceObjects(dev), S_OK);
    SIZE bw;
    bold.GetTextExtent(_T("WWWW"), &bw);
    EXPECT_GT(bw.cx, 4 * w.cx);
    EXPECT_EQ(font.GetTextExtent(NULL, &s), E_FAIL);
    EXPECT_EQ(font.Render3DText(_T("x")), E_NOTIMPL);
}

// DrawText restores the caller's states (the saved state block), draws
// inside the text box only, and DrawTextScaled puts text where it says.
TEST_F(DeviceTest, FontDrawRestoresStatesAndDraws)
{
    CD3DFont font(_T("Courier New"), 10);
    ASSERT_EQ(font.InitDeviceObjects(dev), S_OK);
    ASSERT_EQ(font.RestoreDeviceObjects(), S_OK);
    dev->SetRenderState(D3DRS_ALPHABLENDENABLE, FALSE);
    dev->SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE);
    dev->SetTextureStageState(0, D3DTSS_COLOROP, D3DTOP_SELECTARG2);
    ASSERT_EQ(dev->Clear(0, NULL, D3DCLEAR_TARGET, 0, 1.0f, 0), D3D_OK);
    ASSERT_EQ(dev->BeginScene(), D3D_OK);
    EXPECT_EQ(font.DrawText(2, 2, 0xffffffff, _T("#")), S_OK);
    EXPECT_EQ(font.DrawTextScaled(0.0f, 0.0f, 0.5f, 0.5f, 0.5f, 0xff00ff00, _T("#")), S_OK);
    dev->EndScene();
    DWORD v = 0;
    dev->GetRenderState(D3DRS_ALPHABLENDENABLE, &v);
    EXPECT_EQ(v, static_cast<DWORD>(FALSE));
    dev->GetRenderState(D3DRS_CULLMODE, &v);
    EXPECT_EQ(v, static_cast<DWORD>(D3DCULL_NONE));
    dev->GetTextureStageState(0, D3DTSS_COLOROP, &v);
    EXPECT_EQ(v, static_cast<DWORD>(D3DTOP_SELECTARG2));
    IDirect3DBaseTexture8 *bound = reinterpret_cast<IDirect3DBaseTexture8 *>(1);
    dev->GetTexture(0, &bound);
    EXPECT_EQ(bound, nullptr);

    IDirect3DSurface8 *bb = nullptr, *img = nullptr;
    ASSERT_EQ(dev->GetBackBuffer(0, D3DBACKBUFFER_TYPE_MONO, &bb), D3D_OK);
    ASSERT_EQ(dev->CreateImageSurface(64, 32, D3DFMT_X8R8G8B8, &img), D3D_OK);
    ASSERT_EQ(dev->CopyRects(bb, NULL, 0, img, NULL), D3D_OK);
    D3DLOCKED_RECT lr;
    ASSERT_EQ(img->LockRect(&lr, NULL, D3DLOCK_READONLY), D3D_OK);
    SIZE ext;
    font.GetTextExtent(_T("#"), &ext);
    int white = 0, green = 0, stray = 0;
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 64; ++x) {
            const DWORD p = reinterpret_cast<const DWORD *>(static_cast<const BYTE *>(lr.pBits) + y * lr.Pitch)[x] &
                            0xffffff;
            if (!p) continue;
            const bool in_white = x >= 2 && x < 2 + ext.cx && y >= 2 && y < 2 + ext.cy;
            // DrawTextScaled at (0, 0): the viewport's centre (32, 16), a line of
            // half the viewport's height.
            const bool in_green = x >= 32 && x < 32 + 2 * ext.cx && y >= 16 && y < 32;
            if (in_white && (p & 0xff0000)) ++white;
            else if (in_green && p == (p & 0x00ff00)) ++green;
            else ++stray;
        }
    img->UnlockRect();
    img->Release();
    bb->Release();
    EXPECT_GT(white, 5);
    EXPECT_GT(green, 5);
    EXPECT_EQ(stray, 0);
    font.InvalidateDeviceObjects();
    font.DeleteDeviceObjects();
    EXPECT_EQ(font.DrawText(0, 0, 0, _T("x")), E_FAIL);
}

// The font files come from D3DX_COMPAT_FONT_DIR alone when it is set; a style
// whose file is missing is synthesised from the regular file (italic: sheared,
// so the ink of an 'l' leans right: its top row starts further right than its
// bottom row); a family without its file is E_FAIL.
TEST_F(DeviceTest, FontFilesAndSyntheticStyles)
{
    fwtest::TempDir dir;
    ASSERT_EQ(::symlink("/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf", (dir.path + "/DejaVuSans.ttf").c_str()), 0);
    ::setenv("D3DX_COMPAT_FONT_DIR", dir.path.c_str(), 1);
    CD3DFont serif(_T("Times New Roman"), 12); // DejaVuSerif.ttf is not in the directory
    EXPECT_EQ(serif.InitDeviceObjects(dev), E_FAIL);
    CD3DFont plain(_T("Arial"), 40), slanted(_T("Arial"), 40, D3DFONT_ITALIC);
    ASSERT_EQ(plain.InitDeviceObjects(dev), S_OK);
    ASSERT_EQ(slanted.InitDeviceObjects(dev), S_OK);
    ASSERT_EQ(plain.RestoreDeviceObjects(), S_OK);
    ASSERT_EQ(slanted.RestoreDeviceObjects(), S_OK);
    // The lean of an 'l' drawn with each: x of the first ink in the top and bottom ink rows.
    auto lean = [&](CD3DFont &f) {
        dev->Clear(0, NULL, D3DCLEAR_TARGET, 0, 1.0f, 0);
        dev->BeginScene();
        f.DrawText(10, 0, 0xffffffff, _T("l"));
        dev->EndScene();
        IDirect3DSurface8 *bb = nullptr, *img = nullptr;
        dev->GetBackBuffer(0, D3DBACKBUFFER_TYPE_MONO, &bb);
        dev->CreateImageSurface(64, 32, D3DFMT_X8R8G8B8, &img);
        dev->CopyRects(bb, NULL, 0, img, NULL);
        D3DLOCKED_RECT lr;
        img->LockRect(&lr, NULL, D3DLOCK_READONLY);
        int top = -1, bottom = -1;
        for (int y = 0; y < 32; ++y)
            for (int x = 0; x < 64; ++x)
                if (reinterpret_cast<const DWORD *>(static_cast<const BYTE *>(lr.pBits) + y * lr.Pitch)[x] & 0x800000) {
                    if (top < 0) top = x;
                    bottom = x;
                    break;
                }
        img->UnlockRect();
        img->Release();
        bb->Release();
        return top - bottom;
    };
    EXPECT_EQ(lean(plain), 0);
    EXPECT_GE(lean(slanted), 3);
    ::unsetenv("D3DX_COMPAT_FONT_DIR");
}

TEST(D3DUtil, RefusedCallsSayE_NOTIMPL)
{
    EXPECT_EQ(D3DUtil_CreateVertexShader(NULL, _T("x.vsh"), NULL, NULL), E_NOTIMPL);
    EXPECT_EQ(D3DUtil_SetDeviceCursor(NULL, NULL, FALSE), E_NOTIMPL);
    EXPECT_EQ(DXUtil_ReadIntRegKey(NULL, _T("k"), NULL, 0), E_NOTIMPL);
}

// ---- d3dx_compat extensions of CD3DApplication ----

// lpCmdLine back into arguments: white space, quotes, backslashes before a
// quote (2n -> n, 2n+1 -> n and a quote), other backslashes literal, "" empty.
// Mutation caught: treating every backslash as an escape (a\\b -> a\b).
TEST(FrameworkApi, SplitCommandLineReadsWindowsQuoting)
{
    typedef std::vector<std::string> V;
    EXPECT_EQ(D3DXCompatSplitCommandLine(NULL), V());
    EXPECT_EQ(D3DXCompatSplitCommandLine(" \t "), V());
    EXPECT_EQ(D3DXCompatSplitCommandLine("--out a.png  -x"), (V{"--out", "a.png", "-x"}));
    EXPECT_EQ(D3DXCompatSplitCommandLine("\"with space.png\" \"\""), (V{"with space.png", ""}));
    EXPECT_EQ(D3DXCompatSplitCommandLine("a\\\\b c\\"), (V{"a\\\\b", "c\\"}));
    EXPECT_EQ(D3DXCompatSplitCommandLine("\"q\\\"x\" \"t\\\\\""), (V{"q\"x", "t\\"}));
    EXPECT_EQ(D3DXCompatSplitCommandLine("ab\"c d\"e"), (V{"abc de"}));
}

// A program that calls Create() and drives the device itself (tests,
// benchmarks) cleans up with D3DXCompatCleanup: InvalidateDeviceObjects,
// DeleteDeviceObjects, FinalCleanup in that order, the device released; a
// second call does nothing; a device reference left over is
// D3DAPPERR_NONZEROREFCOUNT. A program's SetErrorDetail survives the
// framework's own ("Render failed at frame 0").
class ProgrammaticApp : public CD3DApplication
{
public:
    std::string calls;
    bool leak = false, fail_render = false;
    IDirect3DVertexBuffer8 *vb = NULL;
    IDirect3DDevice8 *device() const { return m_pd3dDevice; }
    ProgrammaticApp()
    {
        m_dwCreationWidth = 32;
        m_dwCreationHeight = 16;
        m_strWindowTitle = _T("programmatic");
    }
    ~ProgrammaticApp() { D3DXCompatCleanup(); }

protected:
    HRESULT InitDeviceObjects()
    {
        calls += "init ";
        if (leak) m_pd3dDevice->AddRef();
        return m_pd3dDevice->CreateVertexBuffer(64, 0, D3DFVF_XYZ, D3DPOOL_MANAGED, &vb);
    }
    HRESULT RestoreDeviceObjects()
    {
        calls += "restore ";
        return S_OK;
    }
    HRESULT Render()
    {
        if (!fail_render) return S_OK;
        SetErrorDetail("the program's own detail");
        return E_FAIL;
    }
    HRESULT InvalidateDeviceObjects()
    {
        calls += "invalidate ";
        return S_OK;
    }
    HRESULT DeleteDeviceObjects()
    {
        calls += "delete ";
        SAFE_RELEASE(vb);
        return S_OK;
    }
    HRESULT FinalCleanup()
    {
        calls += "final ";
        return S_OK;
    }
};

TEST(FrameworkApi, CleanupWithoutRun)
{
    static int marker;
    ProgrammaticApp app;
    ::testing::internal::CaptureStderr();
    const HRESULT created = app.Create(reinterpret_cast<HINSTANCE>(&marker));
    const std::string err = ::testing::internal::GetCapturedStderr();
    if (FAILED(created)) GTEST_SKIP() << "no device: " << err;
    ASSERT_NE(app.device(), (IDirect3DDevice8 *)NULL);
    EXPECT_EQ(app.calls, "init restore ");
    EXPECT_EQ(app.D3DXCompatCleanup(), S_OK);
    EXPECT_EQ(app.calls, "init restore invalidate delete final ");
    EXPECT_EQ(app.device(), (IDirect3DDevice8 *)NULL);
    EXPECT_EQ(app.D3DXCompatCleanup(), S_OK);
    EXPECT_EQ(app.calls, "init restore invalidate delete final ");
}

TEST(FrameworkApi, CleanupReportsALeakedDevice)
{
    static int marker;
    ProgrammaticApp app;
    app.leak = true;
    ::testing::internal::CaptureStderr();
    const HRESULT created = app.Create(reinterpret_cast<HINSTANCE>(&marker));
    IDirect3DDevice8 *held = app.device();
    HRESULT cleaned = S_OK;
    if (SUCCEEDED(created)) cleaned = app.D3DXCompatCleanup();
    const std::string err = ::testing::internal::GetCapturedStderr();
    if (FAILED(created)) GTEST_SKIP() << "no device: " << err;
    EXPECT_EQ(cleaned, (HRESULT)D3DAPPERR_NONZEROREFCOUNT);
    EXPECT_NE(err.find("programmatic: D3DAPPERR_NONZEROREFCOUNT"), std::string::npos) << err;
    EXPECT_EQ(held->Release(), 0u);
}

TEST(FrameworkApi, ProgramErrorDetailIsKept)
{
    static int marker;
    ProgrammaticApp app;
    app.fail_render = true;
    ::testing::internal::CaptureStderr();
    const HRESULT created = app.Create(reinterpret_cast<HINSTANCE>(&marker));
    if (SUCCEEDED(created)) app.Run();
    const std::string err = ::testing::internal::GetCapturedStderr();
    if (FAILED(created)) GTEST_SKIP() << "no device: " << err;
    EXPECT_NE(err.find("programmatic: error 0x80004005: the program's own detail"), std::string::npos) << err;
    EXPECT_EQ(err.find("Render failed at frame"), std::string::npos) << err;
    EXPECT_EQ(app.device(), (IDirect3DDevice8 *)NULL); // Run cleaned up
}

} // namespace
