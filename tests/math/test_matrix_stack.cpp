// ID3DXMatrixStack: Wine's test_matrix_stack sequence (push/pop/load semantics,
// which pass on native), the right- and left-multiplying methods, COM
// reference counting and the error codes.
#include "math_test_support.h"

using namespace d3dx_compat_test;

namespace {

const D3DXMATRIX kMat1(1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16);
const D3DXMATRIX kMat2(17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32);
constexpr HRESULT kInvalidCall = MAKE_HRESULT(1, 0x876, 2156);  // D3DERR_INVALIDCALL

ID3DXMatrixStack *create()
{
    ID3DXMatrixStack *s = NULL;
    EXPECT_EQ(D3DXCreateMatrixStack(0, &s), S_OK);
    return s;
}

}  // namespace

TEST(MatrixStack, WineSequence)
{
    ID3DXMatrixStack *stack = create();
    ASSERT_NE(stack, (ID3DXMatrixStack *)NULL);
    EXPECT_TRUE(D3DXMatrixIsIdentity(stack->GetTop()));  // an empty stack's top is the identity
    EXPECT_EQ(stack->Pop(), S_OK);                       // popping the last entry succeeds...
    EXPECT_EQ(stack->Push(), S_OK);
    EXPECT_TRUE(D3DXMatrixIsIdentity(stack->GetTop()));  // ...and leaves the identity
    EXPECT_EQ(stack->Push(), S_OK);
    EXPECT_EQ(stack->LoadMatrix(&kMat1), S_OK);
    EXPECT_TRUE(matrix_ulp(*stack->GetTop(), kMat1, 0));
    EXPECT_EQ(stack->Push(), S_OK);  // push duplicates the top
    EXPECT_TRUE(matrix_ulp(*stack->GetTop(), kMat1, 0));
    EXPECT_EQ(stack->LoadMatrix(&kMat2), S_OK);
    EXPECT_TRUE(matrix_ulp(*stack->GetTop(), kMat2, 0));
    EXPECT_EQ(stack->Push(), S_OK);
    EXPECT_TRUE(matrix_ulp(*stack->GetTop(), kMat2, 0));
    EXPECT_EQ(stack->LoadIdentity(), S_OK);
    EXPECT_TRUE(D3DXMatrixIsIdentity(stack->GetTop()));
    EXPECT_EQ(stack->Pop(), S_OK);
    EXPECT_TRUE(matrix_ulp(*stack->GetTop(), kMat2, 0));
    EXPECT_EQ(stack->Pop(), S_OK);
    EXPECT_TRUE(matrix_ulp(*stack->GetTop(), kMat1, 0));
    EXPECT_EQ(stack->Pop(), S_OK);
    EXPECT_TRUE(D3DXMatrixIsIdentity(stack->GetTop()));
    EXPECT_EQ(stack->Pop(), S_OK);
    EXPECT_TRUE(D3DXMatrixIsIdentity(stack->GetTop()));
    EXPECT_EQ(stack->Release(), 0u);
}

TEST(MatrixStack, RightAndLocalMultiplication)
{
    // "X" is top = top * X (about the world origin); "XLocal" is top = X * top (about the
    // local origin). Mutation caught: swapping the operand order of either family.
    ID3DXMatrixStack *s = create();
    ASSERT_NE(s, (ID3DXMatrixStack *)NULL);
    D3DXMATRIX want, x;
    const D3DXVECTOR3 axis(1.0f, 2.0f, -0.5f);
    struct Step {
        const char *name;
        HRESULT (*apply)(ID3DXMatrixStack *, bool local);
        D3DXMATRIX (*matrix)();
    };
    const Step steps[] = {
        {"MultMatrix", [](ID3DXMatrixStack *st, bool l) { return l ? st->MultMatrixLocal(&kMat2) : st->MultMatrix(&kMat2); },
         []() { return kMat2; }},
        {"RotateAxis",
         [](ID3DXMatrixStack *st, bool l) {
             const D3DXVECTOR3 a(1.0f, 2.0f, -0.5f);
             return l ? st->RotateAxisLocal(&a, 0.7f) : st->RotateAxis(&a, 0.7f);
         },
         []() {
             D3DXMATRIX m;
             const D3DXVECTOR3 a(1.0f, 2.0f, -0.5f);
             return *D3DXMatrixRotationAxis(&m, &a, 0.7f);
         }},
        {"RotateYawPitchRoll",
         [](ID3DXMatrixStack *st, bool l) {
             return l ? st->RotateYawPitchRollLocal(0.3f, -0.2f, 1.1f) : st->RotateYawPitchRoll(0.3f, -0.2f, 1.1f);
         },
         []() {
             D3DXMATRIX m;
             return *D3DXMatrixRotationYawPitchRoll(&m, 0.3f, -0.2f, 1.1f);
         }},
        {"Scale", [](ID3DXMatrixStack *st, bool l) { return l ? st->ScaleLocal(2, -3, 4) : st->Scale(2, -3, 4); },
         []() {
             D3DXMATRIX m;
             return *D3DXMatrixScaling(&m, 2, -3, 4);
         }},
        {"Translate",
         [](ID3DXMatrixStack *st, bool l) { return l ? st->TranslateLocal(5, 6, -7) : st->Translate(5, 6, -7); },
         []() {
             D3DXMATRIX m;
             return *D3DXMatrixTranslation(&m, 5, 6, -7);
         }},
    };
    (void)axis;
    for (const Step &st : steps) {
        for (bool local : {false, true}) {
            SCOPED_TRACE(std::string(st.name) + (local ? "Local" : ""));
            EXPECT_EQ(s->LoadMatrix(&kMat1), S_OK);
            EXPECT_EQ(st.apply(s, local), S_OK);
            x = st.matrix();
            if (local)
                D3DXMatrixMultiply(&want, &x, &kMat1);
            else
                D3DXMatrixMultiply(&want, &kMat1, &x);
            EXPECT_TRUE(*s->GetTop() == want);  // bit for bit the D3DXMatrixMultiply result
        }
    }
    EXPECT_EQ(s->Release(), 0u);
}

TEST(MatrixStack, ReferenceCountingAndQueryInterface)
{
    ID3DXMatrixStack *s = create();
    ASSERT_NE(s, (ID3DXMatrixStack *)NULL);
    EXPECT_EQ(s->AddRef(), 2u);
    void *p = NULL;
    EXPECT_EQ(s->QueryInterface(IID_ID3DXMatrixStack, &p), S_OK);
    EXPECT_EQ(p, (void *)s);
    EXPECT_EQ(s->QueryInterface(IID_IUnknown, &p), S_OK);
    EXPECT_EQ(p, (void *)s);
    const IID other = {0x12345678, 0x1234, 0x1234, {1, 2, 3, 4, 5, 6, 7, 8}};
    p = s;
    EXPECT_EQ(s->QueryInterface(other, &p), E_NOINTERFACE);
    EXPECT_EQ(p, (void *)NULL);
    EXPECT_EQ(s->QueryInterface(IID_IUnknown, NULL), E_POINTER);
    EXPECT_EQ(s->Release(), 3u);  // 1 + AddRef + two successful QueryInterface
    EXPECT_EQ(s->Release(), 2u);
    EXPECT_EQ(s->Release(), 1u);
    EXPECT_EQ(s->Release(), 0u);  // destroyed here (ASan reports a leak or double free otherwise)
}

TEST(MatrixStack, ErrorCodesAndDeepStacks)
{
    EXPECT_EQ(D3DXCreateMatrixStack(0, NULL), kInvalidCall);
    ID3DXMatrixStack *s = NULL;
    EXPECT_EQ(D3DXCreateMatrixStack(0x1234u, &s), S_OK);  // Flags unused, as native
    ASSERT_NE(s, (ID3DXMatrixStack *)NULL);
    EXPECT_EQ(s->LoadMatrix(NULL), kInvalidCall);
    EXPECT_EQ(s->MultMatrix(NULL), kInvalidCall);
    EXPECT_EQ(s->MultMatrixLocal(NULL), kInvalidCall);
    EXPECT_EQ(s->RotateAxis(NULL, 1.0f), kInvalidCall);
    EXPECT_EQ(s->RotateAxisLocal(NULL, 1.0f), kInvalidCall);
    EXPECT_TRUE(D3DXMatrixIsIdentity(s->GetTop()));  // the failed calls changed nothing
    // Far past any initial capacity: each level keeps its own matrix.
    for (int i = 0; i < 1000; ++i) {
        EXPECT_EQ(s->Push(), S_OK);
        EXPECT_EQ(s->Translate(1.0f, 0.0f, 0.0f), S_OK);
    }
    EXPECT_EQ(s->GetTop()->_41, 1000.0f);
    for (int i = 999; i >= 0; --i) {
        EXPECT_EQ(s->Pop(), S_OK);
        ASSERT_EQ(s->GetTop()->_41, (float)i);
    }
    EXPECT_EQ(s->Release(), 0u);
}
