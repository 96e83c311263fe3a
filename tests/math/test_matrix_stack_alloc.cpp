// ID3DXMatrixStack's E_OUTOFMEMORY paths. A binary of its own
// (math_alloc_tests): it replaces the global allocation functions, which
// valgrind replaces with its own, so scripts/valgrind.sh's math_tests run keeps
// the plain allocator; this binary runs in the plain and sanitizer passes.
#include "math_test_support.h"

#include <atomic>
#include <cstdlib>
#include <new>

using namespace d3dx_compat_test;

// This binary replaces the global allocation functions so a test can make
// allocations fail (the E_OUTOFMEMORY paths); otherwise they are malloc/free.
namespace {
std::atomic<bool> g_fail_allocations{false};
}
#if defined(__GNUC__) && !defined(__clang__)
// GCC pairs the inlined malloc inside operator new with the free inside operator
// delete at each call site and warns; the pairing is the intended one.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif
void *operator new(std::size_t n)
{
    if (g_fail_allocations.load(std::memory_order_relaxed)) throw std::bad_alloc();
    if (void *p = std::malloc(n ? n : 1)) return p;
    throw std::bad_alloc();
}
void operator delete(void *p) noexcept { std::free(p); }
void operator delete(void *p, std::size_t) noexcept { std::free(p); }
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

namespace {

const D3DXMATRIX kMat1(1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16);

ID3DXMatrixStack *create()
{
    ID3DXMatrixStack *s = NULL;
    EXPECT_EQ(D3DXCreateMatrixStack(0, &s), S_OK);
    return s;
}

}  // namespace

TEST(MatrixStack, OutOfMemoryLeavesEverythingUnchanged)
{
    // Mutation caught: letting bad_alloc escape (std::terminate) or growing the stack before
    // the allocation succeeds (the depth check below).
    ID3DXMatrixStack *s = reinterpret_cast<ID3DXMatrixStack *>(0x1);
    g_fail_allocations = true;
    const HRESULT hr = D3DXCreateMatrixStack(0, &s);
    g_fail_allocations = false;
    EXPECT_EQ(hr, E_OUTOFMEMORY);
    EXPECT_EQ(s, (ID3DXMatrixStack *)NULL);

    s = create();
    ASSERT_NE(s, (ID3DXMatrixStack *)NULL);
    EXPECT_EQ(s->LoadMatrix(&kMat1), S_OK);
    int depth = 1, failed = 0;
    g_fail_allocations = true;
    for (int i = 0; i < 64 && !failed; ++i) {  // the first push that needs more storage fails
        const HRESULT r = s->Push();
        if (r == E_OUTOFMEMORY) {
            failed = 1;
        } else if (r == S_OK) {
            ++depth;
            s->Translate(1.0f, 0.0f, 0.0f);  // level k has _41 = 13 + k
        } else {
            ADD_FAILURE() << "Push returned " << r;
        }
    }
    g_fail_allocations = false;
    EXPECT_EQ(failed, 1);
    EXPECT_EQ(s->GetTop()->_41, 13.0f + (float)(depth - 1));  // the failed push changed nothing
    for (int i = 1; i < depth; ++i) EXPECT_EQ(s->Pop(), S_OK);
    EXPECT_TRUE(*s->GetTop() == kMat1);  // exactly `depth` levels
    EXPECT_EQ(s->Push(), S_OK);           // and the stack works again afterwards
    EXPECT_EQ(s->Release(), 0u);
}
