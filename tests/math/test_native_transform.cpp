// D3DXMatrixTransformation, AffineTransformation, RotationQuaternion,
// RotationYawPitchRoll and Shadow against the vectors of Wine's d3dx9 math tests
// (expected values recorded on native Windows D3DX), with the same per-case ULP
// budgets: the 63 NULL/non-NULL argument combinations of Transformation Wine
// lists (all but the all-six one), then the scaling-rotation cases with exact
// integer results.
#include "math_test_support.h"

using namespace d3dx_compat_test;

namespace {

const D3DXVECTOR3 kAt(-2.0f, 13.0f, -9.0f), kAxis(1.0f, -3.0f, 7.0f), kEye(8.0f, -5.0f, 5.75f),
    kLast(9.7f, -8.6f, 1.3f);
const D3DXQUATERNION kQ(1.0f, -4.0f, 7.0f, -11.0f), kR(0.87f, 0.65f, 0.43f, 0.21f);

struct Block {
    float m[3][3];
};
const Block kI = {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
const Block kR3 = {{{-0.2148f, 1.3116f, 0.4752f}, {0.9504f, -0.8836f, 0.9244f}, {1.0212f, 0.1936f, -1.3588f}}};
const Block kS3 = {{{1, 0, 0}, {0, -3, 0}, {0, 0, 7}}};
const Block kRS3 = {{{-0.2148f, 1.3116f, 0.4752f}, {-2.8512f, 2.6508f, -2.7732f}, {7.148399f, 1.3552f, -9.5116f}}};
const Block kQ3 = {{{25521, 39984, 20148}, {39984, 4933, -3324}, {20148, -3324, -5153}}};
const Block kQR3 = {{{53094.015625f, 2044.133789f, 21711.6875f},
                     {-7294.705078f, 47440.683594f, 28077.113281f},
                     {-12749.161133f, 28365.580078f, 13503.520508f}}};
const Block kR3b = {{{-0.21480007f, 1.3116000f, 0.47520003f},
                     {0.95040143f, -0.88360137f, 0.92439979f},
                     {1.0212044f, 0.19359307f, -1.3588026f}}};

D3DXMATRIX affine(const Block &b, float tx, float ty, float tz)
{
    D3DXMATRIX m;
    for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) m.m[i][j] = b.m[i][j];
        m.m[i][3] = 0.0f;
    }
    m.m[3][0] = tx, m.m[3][1] = ty, m.m[3][2] = tz, m.m[3][3] = 1.0f;
    return m;
}

// Which arguments are passed: scaling centre (at), scaling rotation (q), scaling (axis),
// rotation centre (eye), rotation (r), translation (last).
enum : unsigned { SC = 1, SR = 2, S = 4, RC = 8, ROT = 16, T = 32 };

struct Case {
    unsigned args;
    const Block *block;
    float tx, ty, tz;
    uint32_t ulps;
};

const float L0 = 9.7f, L1 = -8.6f, L2 = 1.3f;
const Case kCases[] = {
    {0, &kI, 0, 0, 0, 0},
    {T, &kI, L0, L1, L2, 0},
    {ROT, &kR3, 0, 0, 0, 8},
    {RC, &kI, 0, 0, 0, 0},
    {S, &kS3, 0, 0, 0, 0},
    {SR, &kI, 0, 0, 0, 0},
    {SC, &kI, 0, 0, 0, 0},
    {ROT | T, &kR3, L0, L1, L2, 8},
    {RC | T, &kI, L0, L1, L2, 0},
    {S | T, &kS3, L0, L1, L2, 0},
    {SR | T, &kI, L0, L1, L2, 0},
    {SC | T, &kI, L0, L1, L2, 0},
    {RC | ROT, &kR3, 8.5985f, -21.024f, 14.383499f, 8},
    {S | ROT, &kRS3, 0, 0, 0, 8},
    {SR | ROT, &kR3, 0, 0, 0, 8},
    {SC | ROT, &kR3, 0, 0, 0, 8},
    {S | RC, &kS3, 0, 0, 0, 0},
    {SR | RC, &kI, 0, 0, 0, 0},
    {SC | RC, &kI, 0, 0, 0, 0},
    {SR | S, &kQ3, 0, 0, 0, 0},
    {SC | S, &kS3, 0, 52, 54, 0},
    {SC | SR, &kI, 0, 0, 0, 0},
    {RC | ROT | T, &kR3, 18.2985f, -29.624001f, 15.683499f, 8},
    {S | ROT | T, &kRS3, L0, L1, L2, 8},
    {SR | ROT | T, &kR3, L0, L1, L2, 8},
    {SC | ROT | T, &kR3, L0, L1, L2, 8},
    {S | RC | T, &kS3, L0, L1, L2, 0},
    {SR | RC | T, &kI, L0, L1, L2, 0},
    {SC | RC | T, &kI, L0, L1, L2, 0},
    {SR | S | T, &kQ3, L0, L1, L2, 0},
    {SC | S | T, &kS3, 9.7f, 43.400002f, 55.299999f, 0},
    {SC | SR | T, &kI, L0, L1, L2, 0},
    {S | RC | ROT, &kRS3, 8.5985f, -21.024f, 14.383499f, 8},
    {SR | RC | ROT, &kR3, 8.5985f, -21.024f, 14.383499f, 8},
    {SC | RC | ROT, &kR3, 8.5985f, -21.024f, 14.383499f, 8},
    {SR | S | ROT, &kQR3, 0, 0, 0, 32},
    {SC | S | ROT, &kRS3, 104.565598f, -35.492798f, -25.3064f, 8},
    {SC | SR | ROT, &kR3, 0, 0, 0, 8},
    {SR | S | RC, &kQ3, 0, 0, 0, 0},
    {SC | S | RC, &kS3, 0, 52, 54, 0},
    {SC | SR | RC, &kI, 0, 0, 0, 0},
    {SC | SR | S, &kQ3, -287420.0f, -14064.0f, 37122.0f, 0},
    {S | RC | ROT | T, &kRS3, 18.2985f, -29.624001f, 15.683499f, 8},
    {SR | RC | ROT | T, &kR3, 18.2985f, -29.624001f, 15.683499f, 8},
    {SC | RC | ROT | T, &kR3, 18.2985f, -29.624001f, 15.683499f, 8},
    {SR | S | ROT | T, &kQR3, L0, L1, L2, 32},
    {SC | S | ROT | T, &kRS3, 114.265594f, -44.092796f, -24.006401f, 8},
    {SC | SR | ROT | T, &kR3, L0, L1, L2, 8},
    {SR | S | RC | T, &kQ3, L0, L1, L2, 0},
    {SC | S | RC | T, &kS3, 9.7f, 43.400002f, 55.299999f, 0},
    {SC | SR | RC | T, &kI, L0, L1, L2, 0},
    {SC | SR | S | T, &kQ3, -287410.3125f, -14072.599609f, 37123.300781f, 0},
    {SR | S | RC | ROT, &kQR3, 8.598499f, -21.024f, 14.383499f, 32},
    {SC | S | RC | ROT, &kRS3, 113.164093f, -56.5168f, -10.922897f, 8},
    {SC | SR | RC | ROT, &kR3, 8.5985f, -21.024f, 14.383499f, 8},
    {SC | SR | S | ROT, &kQR3, 86280.34375f, -357366.3125f, -200024.125f, 32},
    {SC | SR | S | RC, &kQ3, -287410.3125f, -14064.0f, 37122.0f, 512},
    {SC | SR | S | RC | ROT, &kQR3, 86280.34375f, -357366.3125f, -200009.75f, 2048},
    {SC | SR | S | RC | T, &kQ3, -287410.3125f, -14072.599609f, 37123.300781f, 0},
    {SC | SR | S | ROT | T, &kQR3, 86290.046875f, -357374.90625f, -200022.828125f, 32},
    {SC | SR | RC | ROT | T, &kR3b, 18.298532f, -29.624001f, 15.683499f, 512},
    {SC | S | RC | ROT | T, &kRS3, 122.86409f, -65.116798f, -9.622897f, 8},
    {SR | S | RC | ROT | T, &kQR3, 18.2985f, -29.624001f, 15.683499f, 32},
};

D3DXMATRIX transformation(unsigned a)
{
    D3DXMATRIX m = identity() * 42.0f;  // every element must be written
    EXPECT_EQ(D3DXMatrixTransformation(&m, a & SC ? &kAt : NULL, a & SR ? &kQ : NULL, a & S ? &kAxis : NULL,
                                       a & RC ? &kEye : NULL, a & ROT ? &kR : NULL, a & T ? &kLast : NULL),
              &m);
    return m;
}

}  // namespace

// Mutations caught (checked): using Msr instead of Msr^-1 (the conjugate's rotation) breaks
// the kQ3/kQR3 rows; dropping the scaling centre's return translation breaks {SC|S} (0, 52, 54).
TEST(NativeTransformation, SixtyThreeArgumentCombinations)
{
    EXPECT_EQ(sizeof kCases / sizeof kCases[0], 63u);
    for (const Case &c : kCases) {
        SCOPED_TRACE("args mask " + std::to_string(c.args));
        EXPECT_TRUE(matrix_ulp(transformation(c.args), affine(*c.block, c.tx, c.ty, c.tz), c.ulps));
    }
}

TEST(NativeTransformation, ScalingRotationIntegerCases)
{
    struct S {
        D3DXQUATERNION q;
        D3DXVECTOR3 s;
        Block b;
    };
    const S cases[] = {
        {D3DXQUATERNION(1, 1, 1, 1), D3DXVECTOR3(1, 1, 2), {{{41, -12, -24}, {-12, 25, -12}, {-24, -12, 34}}}},
        {D3DXQUATERNION(1, 1, 1, 1), D3DXVECTOR3(1, 1, 3), {{{57, -12, -36}, {-12, 25, -12}, {-36, -12, 43}}}},
        {D3DXQUATERNION(1, 1, 1, 0), D3DXVECTOR3(1, 1, 3), {{{25, 0, -20}, {0, 25, -20}, {-20, -20, 35}}}},
        {D3DXQUATERNION(1, 1, 0, 0), D3DXVECTOR3(1, 1, 3), {{{5, -4, 0}, {-4, 5, 0}, {0, 0, 27}}}},
        {D3DXQUATERNION(1, 0, 0, 0), D3DXVECTOR3(5, 2, 1), {{{5, 0, 0}, {0, 2, 0}, {0, 0, 1}}}},
        {D3DXQUATERNION(1, 0, 0, 0), D3DXVECTOR3(1, 4, 1), {{{1, 0, 0}, {0, 4, 0}, {0, 0, 1}}}},
        {D3DXQUATERNION(0, 1, 0, 0), D3DXVECTOR3(1, 4, 1), {{{1, 0, 0}, {0, 4, 0}, {0, 0, 1}}}},
        {D3DXQUATERNION(1, 0, 0, 1), D3DXVECTOR3(1, 4, 1), {{{1, 0, 0}, {0, 8, -6}, {0, -6, 17}}}},
        {D3DXQUATERNION(1, 0, 0, 1), D3DXVECTOR3(0, 4, 0), {{{0, 0, 0}, {0, 4, -8}, {0, -8, 16}}}},
        {D3DXQUATERNION(0, 1, 0, 1), D3DXVECTOR3(1, 4, 1), {{{5, 0, 0}, {0, 4, 0}, {0, 0, 5}}}},
        {D3DXQUATERNION(1, 0, 0, 0), D3DXVECTOR3(1, 1, 3), {{{1, 0, 0}, {0, 1, 0}, {0, 0, 3}}}},
        {D3DXQUATERNION(11, 13, 15, 17), D3DXVECTOR3(3, 3, 3),
         {{{3796587, -1377948, -1589940}, {-1377948, 3334059, -1879020}, {-1589940, -1879020, 2794443}}}},
        {D3DXQUATERNION(11, 13, 15, 17), D3DXVECTOR3(1, 1, 1),
         {{{1265529, -459316, -529980}, {-459316, 1111353, -626340}, {-529980, -626340, 931481}}}},
        {D3DXQUATERNION(11, 13, 15, 17), D3DXVECTOR3(1, 1, 3),
         {{{2457497, -434612, -1423956}, {-434612, 1111865, -644868}, {-1423956, -644868, 1601963}}}},
        {D3DXQUATERNION(11, 13, 15, 17), D3DXVECTOR3(0, 0, 3),
         {{{1787952, 37056, -1340964}, {37056, 768, -27792}, {-1340964, -27792, 1005723}}}},
        {D3DXQUATERNION(11, 13, 15, 17), D3DXVECTOR3(0, 0, 1),
         {{{595984, 12352, -446988}, {12352, 256, -9264}, {-446988, -9264, 335241}}}},
        {D3DXQUATERNION(11, 13, 15, 17), D3DXVECTOR3(0, 3, 0),
         {{{150528, 464352, -513408}, {464352, 1432443, -1583772}, {-513408, -1583772, 1751088}}}},
        {D3DXQUATERNION(11, 13, 15, 17), D3DXVECTOR3(0, 1, 0),
         {{{50176, 154784, -171136}, {154784, 477481, -527924}, {-171136, -527924, 583696}}}},
        {D3DXQUATERNION(11, 13, 15, 17), D3DXVECTOR3(1, 0, 0),
         {{{619369, -626452, 88144}, {-626452, 633616, -89152}, {88144, -89152, 12544}}}},
    };
    for (const S &c : cases) {
        D3DXMATRIX m;
        D3DXMatrixTransformation(&m, NULL, &c.q, &c.s, NULL, NULL, NULL);
        EXPECT_TRUE(matrix_ulp(m, affine(c.b, 0, 0, 0), 0));
    }
}

TEST(NativeTransformation, AliasesEveryInput)
{
    // pOut overlapping the inputs: the result equals the out-of-place one.
    const D3DXMATRIX want = transformation(SC | SR | S | RC | ROT | T);
    D3DXMATRIX buf;
    D3DXVECTOR3 *v = reinterpret_cast<D3DXVECTOR3 *>(&buf._11);
    D3DXQUATERNION *q = reinterpret_cast<D3DXQUATERNION *>(&buf._31);
    v[0] = kAt;  // scaling centre lives in pOut's first row
    q[0] = kQ;   // scaling rotation in the third row
    D3DXMatrixTransformation(&buf, &v[0], &q[0], &kAxis, &kEye, &kR, &kLast);
    EXPECT_TRUE(buf == want);
}

TEST(NativeAffineTransformation, WineVectorsAndNullArguments)
{
    const Block b = {{{-459.239990f, -576.719971f, -263.440002f},
                      {519.760010f, -352.440002f, -277.679993f},
                      {363.119995f, -121.040001f, -117.479996f}}};
    const Block sc = {{{3.56f, 0, 0}, {0, 3.56f, 0}, {0, 0, 3.56f}}};
    D3DXMATRIX m;
    EXPECT_EQ(D3DXMatrixAffineTransformation(&m, 3.56f, &kAt, &kQ, &kAxis), &m);
    EXPECT_TRUE(matrix_ulp(m, affine(b, -1239.0f, 667.0f, 567.0f), 0));
    D3DXMatrixAffineTransformation(&m, 3.56f, NULL, &kQ, &kAxis);
    EXPECT_TRUE(matrix_ulp(m, affine(b, 1.0f, -3.0f, 7.0f), 0));
    D3DXMatrixAffineTransformation(&m, 3.56f, &kAt, &kQ, NULL);
    EXPECT_TRUE(matrix_ulp(m, affine(b, -1240.0f, 670.0f, 560.0f), 0));  // catches a dropped centre term
    D3DXMatrixAffineTransformation(&m, 3.56f, NULL, &kQ, NULL);
    EXPECT_TRUE(matrix_ulp(m, affine(b, 0, 0, 0), 0));
    D3DXMatrixAffineTransformation(&m, 3.56f, NULL, NULL, &kAxis);
    EXPECT_TRUE(matrix_ulp(m, affine(sc, 1.0f, -3.0f, 7.0f), 0));
    D3DXMatrixAffineTransformation(&m, 3.56f, &kAt, NULL, &kAxis);  // centre ignored without rotation
    EXPECT_TRUE(matrix_ulp(m, affine(sc, 1.0f, -3.0f, 7.0f), 0));
    D3DXMatrixAffineTransformation(&m, 3.56f, &kAt, NULL, NULL);
    EXPECT_TRUE(matrix_ulp(m, affine(sc, 0, 0, 0), 0));
    D3DXMatrixAffineTransformation(&m, 3.56f, NULL, NULL, NULL);
    EXPECT_TRUE(matrix_ulp(m, affine(sc, 0, 0, 0), 0));
}

TEST(NativeRotationQuaternion, UnnormalizedQuaternionExact)
{
    // Mutation caught: normalizing q first (native does not) gives a rotation, not these integers.
    D3DXMATRIX m = identity() * 42.0f;
    EXPECT_EQ(D3DXMatrixRotationQuaternion(&m, &kQ), &m);
    const Block b = {{{-129, -162, -74}, {146, -99, -78}, {102, -34, -33}}};
    EXPECT_TRUE(matrix_ulp(m, affine(b, 0, 0, 0), 0));
}

TEST(NativeRotationYawPitchRoll, WineVector)
{
    const float angle = D3DX_PI / 3.0f;
    D3DXMATRIX m = identity() * 42.0f;
    EXPECT_EQ(D3DXMatrixRotationYawPitchRoll(&m, 3.0f * angle / 5.0f, angle, 3.0f * angle / 17.0f), &m);
    const Block b = {{{0.88877726f, 0.091874748f, -0.44903678f},
                      {0.35171318f, 0.49148652f, 0.79670501f},
                      {0.29389259f, -0.86602545f, 0.40450847f}}};
    // Mutation caught: composing yaw*pitch*roll instead of roll*pitch*yaw moves m[2][1] off -sin(pitch).
    EXPECT_TRUE(matrix_ulp(m, affine(b, 0, 0, 0), 64));
    // And it is the product Rz(roll) * Rx(pitch) * Ry(yaw).
    D3DXMATRIX z, x, y, zxy;
    D3DXMatrixRotationZ(&z, 0.3f);
    D3DXMatrixRotationX(&x, -1.1f);
    D3DXMatrixRotationY(&y, 2.0f);
    zxy = z * x * y;
    D3DXMatrixRotationYawPitchRoll(&m, 2.0f, -1.1f, 0.3f);
    EXPECT_TRUE(matrix_near(m, zxy, 4e-7f));
}

TEST(NativeShadow, WineVector)
{
    const D3DXVECTOR4 light(9.6f, 8.5f, 7.4f, 6.3f);
    const D3DXPLANE plane(-3.0f, -1.0f, 4.0f, 7.0f);
    D3DXMATRIX m;
    EXPECT_EQ(D3DXMatrixShadow(&m, &light, &plane), &m);
    const D3DXMATRIX want(12.786773f, 5.0009613f, 4.3537784f, 3.7065949f, 1.8827150f, 8.8056154f, 1.4512594f,
                          1.2355317f, -7.5308599f, -6.6679487f, 1.3335901f, -4.9421268f, -13.179006f, -11.668910f,
                          -10.158816f, -1.5100943f);
    EXPECT_TRUE(matrix_ulp(m, want, 8));  // the unnormalized plane would scale every element by sqrt(26)
    // A point on the plane is a fixed point; any point is projected onto the plane.
    const D3DXVECTOR3 p(1.0f, 2.0f, 3.0f);
    D3DXVECTOR3 s;
    D3DXVec3TransformCoord(&s, &p, &m);
    EXPECT_NEAR(D3DXPlaneDotCoord(&plane, &s), 0.0f, 1e-4f);
}
