// ID3DXMatrixStack: a COM object holding a stack of matrices, the top of which
// the "X" methods multiply on the right and the "XLocal" methods on the left.
#include <new>
#include <vector>

#include "d3dx8math.h"

namespace {

// D3DERR_INVALIDCALL without pulling the device header into the math library.
constexpr HRESULT kInvalidCall = MAKE_HRESULT(1, 0x876, 2156);

class MatrixStack final : public ID3DXMatrixStack {
public:
    MatrixStack() : stack_(1) { D3DXMatrixIdentity(&stack_[0]); }

    HRESULT STDMETHODCALLTYPE QueryInterface(REFIID riid, void **ppvObj) override
    {
        if (!ppvObj) return E_POINTER;
        if (riid == IID_IUnknown || riid == IID_ID3DXMatrixStack) {
            AddRef();
            *ppvObj = static_cast<ID3DXMatrixStack *>(this);
            return S_OK;
        }
        *ppvObj = NULL;
        return E_NOINTERFACE;
    }
    ULONG STDMETHODCALLTYPE AddRef() override { return ++refcount_; }
    ULONG STDMETHODCALLTYPE Release() override
    {
        const ULONG left = --refcount_;
        if (left == 0) delete this;
        return left;
    }

    // Popping the last entry succeeds and changes nothing (native).
    HRESULT STDMETHODCALLTYPE Pop() override
    {
        if (stack_.size() > 1) stack_.pop_back();
        return S_OK;
    }
    HRESULT STDMETHODCALLTYPE Push() override
    {
        try {
            const D3DXMATRIX top = stack_.back();
            stack_.push_back(top);
        } catch (const std::bad_alloc &) {
            return E_OUTOFMEMORY; // the stack is unchanged (strong guarantee of push_back)
        }
        return S_OK;
    }
    HRESULT STDMETHODCALLTYPE LoadIdentity() override
    {
        D3DXMatrixIdentity(&stack_.back());
        return S_OK;
    }
    HRESULT STDMETHODCALLTYPE LoadMatrix(CONST D3DXMATRIX *pM) override
    {
        if (!pM) return kInvalidCall;
        stack_.back() = *pM;
        return S_OK;
    }
    HRESULT STDMETHODCALLTYPE MultMatrix(CONST D3DXMATRIX *pM) override
    {
        if (!pM) return kInvalidCall;
        return right(*pM);
    }
    HRESULT STDMETHODCALLTYPE MultMatrixLocal(CONST D3DXMATRIX *pM) override
    {
        if (!pM) return kInvalidCall;
        return left(*pM);
    }
    HRESULT STDMETHODCALLTYPE RotateAxis(CONST D3DXVECTOR3 *pV, FLOAT Angle) override
    {
        if (!pV) return kInvalidCall;
        D3DXMATRIX m;
        return right(*D3DXMatrixRotationAxis(&m, pV, Angle));
    }
    HRESULT STDMETHODCALLTYPE RotateAxisLocal(CONST D3DXVECTOR3 *pV, FLOAT Angle) override
    {
        if (!pV) return kInvalidCall;
        D3DXMATRIX m;
        return left(*D3DXMatrixRotationAxis(&m, pV, Angle));
    }
    HRESULT STDMETHODCALLTYPE RotateYawPitchRoll(FLOAT Yaw, FLOAT Pitch, FLOAT Roll) override
    {
        D3DXMATRIX m;
        return right(*D3DXMatrixRotationYawPitchRoll(&m, Yaw, Pitch, Roll));
    }
    HRESULT STDMETHODCALLTYPE RotateYawPitchRollLocal(FLOAT Yaw, FLOAT Pitch, FLOAT Roll) override
    {
        D3DXMATRIX m;
        return left(*D3DXMatrixRotationYawPitchRoll(&m, Yaw, Pitch, Roll));
    }
    HRESULT STDMETHODCALLTYPE Scale(FLOAT x, FLOAT y, FLOAT z) override
    {
        D3DXMATRIX m;
        return right(*D3DXMatrixScaling(&m, x, y, z));
    }
    HRESULT STDMETHODCALLTYPE ScaleLocal(FLOAT x, FLOAT y, FLOAT z) override
    {
        D3DXMATRIX m;
        return left(*D3DXMatrixScaling(&m, x, y, z));
    }
    HRESULT STDMETHODCALLTYPE Translate(FLOAT x, FLOAT y, FLOAT z) override
    {
        D3DXMATRIX m;
        return right(*D3DXMatrixTranslation(&m, x, y, z));
    }
    HRESULT STDMETHODCALLTYPE TranslateLocal(FLOAT x, FLOAT y, FLOAT z) override
    {
        D3DXMATRIX m;
        return left(*D3DXMatrixTranslation(&m, x, y, z));
    }
    D3DXMATRIX *STDMETHODCALLTYPE GetTop() override { return &stack_.back(); }

private:
    ~MatrixStack() = default;

    HRESULT right(const D3DXMATRIX &m) // top = top * m
    {
        D3DXMatrixMultiply(&stack_.back(), &stack_.back(), &m);
        return S_OK;
    }
    HRESULT left(const D3DXMATRIX &m) // top = m * top
    {
        D3DXMatrixMultiply(&stack_.back(), &m, &stack_.back());
        return S_OK;
    }

    ULONG refcount_ = 1;
    std::vector<D3DXMATRIX> stack_;
};

} // namespace

extern "C" HRESULT WINAPI D3DXCreateMatrixStack(DWORD Flags, LPD3DXMATRIXSTACK *ppStack)
{
    (void)Flags; // unused, as native ("set to 0")
    if (!ppStack) return kInvalidCall;
    *ppStack = NULL;
    try {
        *ppStack = new MatrixStack();
    } catch (const std::bad_alloc &) {
        return E_OUTOFMEMORY;
    }
    return S_OK;
}
