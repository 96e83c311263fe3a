// Output safety: D3DXSaveSurfaceToFileA / D3DXSaveTextureToFileA
// (and write_file_atomic under them) on a destination that cannot take the
// file. Three ways the write fails, each for a new file and for an existing one:
//  - ReadOnlyMount: the directory is a read-only tmpfs (root only: chmod does
//    not stop root, so a real read-only mount is used; skipped with the reason
//    when mount(2) is not permitted);
//  - FullDisk: a 64 KiB tmpfs that the ~256 KiB PNG does not fit (root only);
//  - FileSizeLimit: RLIMIT_FSIZE of 4 KiB with SIGXFSZ ignored, so write(2)
//    fails with EFBIG (works everywhere, no privileges).
// Every failing call must return E_FAIL, print one message naming the path and
// the errno text, leave no file at a new target and no temporary file, and
// leave an existing target byte for byte as it was. A positive control per
// scenario shows the setup is not what makes the calls fail (a small file that
// fits / a writable remount succeeds).
// Mutations caught: not unlinking the temporary on a failed write (leftover
// ".x.png.tmp-*" entry), writing in place instead of temp+rename (partial or
// truncated existing file), ignoring write(2)'s error or short count (success
// reported, or rename of a truncated temp over the existing file), a message
// without the path or strerror text.
#include "d3dx8tex.h"

#include "image_codec.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <ostream>
#include <string>
#include <vector>

#include <dirent.h>
#include <sys/mount.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

namespace {

enum class Scenario { ReadOnlyMount, FullDisk, FileSizeLimit };

const char *name_of(Scenario s)
{
    switch (s) {
    case Scenario::ReadOnlyMount: return "ReadOnlyMount";
    case Scenario::FullDisk: return "FullDisk";
    case Scenario::FileSizeLimit: return "FileSizeLimit";
    }
    return "?";
}

void PrintTo(Scenario s, std::ostream *os) { *os << name_of(s); }  // test names in ctest

int errno_of(Scenario s)
{
    switch (s) {
    case Scenario::ReadOnlyMount: return EROFS;
    case Scenario::FullDisk: return ENOSPC;
    case Scenario::FileSizeLimit: return EFBIG;
    }
    return 0;
}

constexpr rlim_t kFileSizeLimit = 4096;
const char kExistingName[] = "keep.png";
const char kNewName[] = "new.png";

std::vector<std::string> entries(const std::string &d)
{
    std::vector<std::string> names;
    if (DIR *h = ::opendir(d.c_str())) {
        while (dirent *e = ::readdir(h))
            if (std::strcmp(e->d_name, ".") && std::strcmp(e->d_name, "..")) names.push_back(e->d_name);
        ::closedir(h);
    }
    std::sort(names.begin(), names.end());
    return names;
}

std::string slurp(const std::string &path)
{
    std::ifstream f(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
}

bool exists(const std::string &path)
{
    struct stat st;
    return ::stat(path.c_str(), &st) == 0;
}

// xorshift noise: incompressible, so the PNG of a 256x256 A8R8G8B8 image is ~256 KiB.
void fill_noise(const D3DLOCKED_RECT &lr, UINT w, UINT h, uint32_t seed)
{
    uint32_t x = seed | 1u;
    for (UINT y = 0; y < h; ++y) {
        uint32_t *row = reinterpret_cast<uint32_t *>(static_cast<uint8_t *>(lr.pBits) + size_t(y) * lr.Pitch);
        for (UINT i = 0; i < w; ++i) {
            x ^= x << 13;
            x ^= x >> 17;
            x ^= x << 5;
            row[i] = x;
        }
    }
}

class OutputSafety : public ::testing::TestWithParam<Scenario> {
protected:
    void SetUp() override
    {
        std::string templ = ::testing::TempDir() + "d3dx_outsafe_XXXXXX";
        ASSERT_NE(::mkdtemp(&templ[0]), nullptr) << std::strerror(errno);
        dir_ = templ;

        if (GetParam() != Scenario::FileSizeLimit) {
            const char *opts = GetParam() == Scenario::FullDisk ? "size=64k,mode=0755" : "size=1m,mode=0755";
            if (::mount("tmpfs", dir_.c_str(), "tmpfs", MS_NOSUID | MS_NODEV, opts) != 0)
                GTEST_SKIP() << "cannot mount a tmpfs on " << dir_ << " (" << std::strerror(errno)
                             << "; needs root / CAP_SYS_ADMIN); FileSizeLimit covers the failed write without it";
            mounted_ = true;
        }
        // The existing file the failed saves must not touch: a small valid PNG.
        d3dx_compat::ImageRgba8 small;
        small.width = small.height = 2;
        small.pixels = {1, 2, 3, 255, 4, 5, 6, 255, 7, 8, 9, 255, 10, 11, 12, 255};
        std::vector<uint8_t> bytes;
        ASSERT_TRUE(d3dx_compat::encode_png(small, false, &bytes).ok());
        ASSERT_TRUE(d3dx_compat::write_file_atomic(existing(), bytes.data(), bytes.size()).ok());
        existing_bytes_ = slurp(existing());
        ASSERT_FALSE(existing_bytes_.empty());

        d3d_ = Direct3DCreate8(D3D_SDK_VERSION);
        if (!d3d_) GTEST_SKIP() << "Direct3DCreate8 returned NULL";
        D3DPRESENT_PARAMETERS pp = {};
        pp.BackBufferWidth = 8;
        pp.BackBufferHeight = 8;
        pp.BackBufferFormat = D3DFMT_X8R8G8B8;
        pp.BackBufferCount = 1;
        pp.SwapEffect = D3DSWAPEFFECT_DISCARD;
        pp.Windowed = TRUE;
        const HRESULT hr = d3d_->CreateDevice(D3DADAPTER_DEFAULT, D3DDEVTYPE_HAL, nullptr,
                                              D3DCREATE_SOFTWARE_VERTEXPROCESSING, &pp, &dev_);
        if (FAILED(hr) || !dev_) GTEST_SKIP() << "no headless GL device (CreateDevice returned 0x" << std::hex << hr << ")";

        ASSERT_EQ(dev_->CreateImageSurface(kSize, kSize, D3DFMT_A8R8G8B8, &surface_), D3D_OK);
        D3DLOCKED_RECT lr;
        ASSERT_EQ(surface_->LockRect(&lr, nullptr, 0), D3D_OK);
        fill_noise(lr, kSize, kSize, 12345u);
        surface_->UnlockRect();
        ASSERT_EQ(dev_->CreateTexture(kSize, kSize, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &texture_), D3D_OK);
        ASSERT_EQ(texture_->LockRect(0, &lr, nullptr, 0), D3D_OK);
        fill_noise(lr, kSize, kSize, 777u);
        texture_->UnlockRect(0);

        // Now make the destination refuse the file.
        if (GetParam() == Scenario::ReadOnlyMount) {
            ASSERT_EQ(::mount(nullptr, dir_.c_str(), nullptr, MS_REMOUNT | MS_RDONLY | MS_NOSUID | MS_NODEV, nullptr), 0)
                << std::strerror(errno);
        } else if (GetParam() == Scenario::FileSizeLimit) {
            limit_file_size();
        }
    }

    void TearDown() override
    {
        restore_file_size();
        if (surface_) surface_->Release();
        if (texture_) texture_->Release();
        if (dev_) {
            EXPECT_EQ(dev_->Release(), 0u) << "something still holds the device";
        }
        if (d3d_) d3d_->Release();
        if (mounted_ && ::umount2(dir_.c_str(), MNT_DETACH) != 0)
            ADD_FAILURE() << "umount " << dir_ << ": " << std::strerror(errno);
        if (!dir_.empty()) std::system(("rm -rf '" + dir_ + "'").c_str());
    }

    void limit_file_size()
    {
        ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &saved_limit_), 0);
        old_xfsz_ = std::signal(SIGXFSZ, SIG_IGN);  // else the write kills the process instead of failing
        rlimit lim = saved_limit_;
        lim.rlim_cur = kFileSizeLimit;
        ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &lim), 0) << std::strerror(errno);
        limited_ = true;
    }
    void restore_file_size()
    {
        if (!limited_) return;
        ::setrlimit(RLIMIT_FSIZE, &saved_limit_);
        std::signal(SIGXFSZ, old_xfsz_);
        limited_ = false;
    }

    std::string existing() const { return dir_ + "/" + kExistingName; }

    // The call failed as it should: E_FAIL, one message with the path and the
    // errno text, nothing new in the directory, the existing file unchanged.
    void expect_clean_failure(HRESULT hr, const std::string &err, const std::string &target, const char *what)
    {
        SCOPED_TRACE(std::string(what) + " -> " + target);
        EXPECT_EQ(hr, E_FAIL);
        EXPECT_NE(err.find(target), std::string::npos) << err;
        EXPECT_NE(err.find(std::strerror(errno_of(GetParam()))), std::string::npos) << err;
        EXPECT_EQ(err.find("d3dx_compat: "), 0u) << err;
        EXPECT_EQ(entries(dir_), std::vector<std::string>{kExistingName}) << "partial or temporary file left";
        EXPECT_TRUE(slurp(existing()) == existing_bytes_) << "existing file changed";
    }

    static constexpr UINT kSize = 256;
    std::string dir_;
    std::string existing_bytes_;
    bool mounted_ = false;
    bool limited_ = false;
    rlimit saved_limit_ = {};
    void (*old_xfsz_)(int) = SIG_DFL;
    IDirect3D8 *d3d_ = nullptr;
    IDirect3DDevice8 *dev_ = nullptr;
    IDirect3DSurface8 *surface_ = nullptr;
    IDirect3DTexture8 *texture_ = nullptr;
};

TEST_P(OutputSafety, SaveFailsCleanly)
{
    for (const char *name : {kNewName, kExistingName}) {
        const std::string target = dir_ + "/" + name;
        for (D3DXIMAGE_FILEFORMAT ff : {D3DXIFF_PNG, D3DXIFF_BMP}) {
            ::testing::internal::CaptureStderr();
            const HRESULT hr = D3DXSaveSurfaceToFileA(target.c_str(), ff, surface_, nullptr, nullptr);
            expect_clean_failure(hr, ::testing::internal::GetCapturedStderr(), target,
                                 ff == D3DXIFF_PNG ? "D3DXSaveSurfaceToFileA PNG" : "D3DXSaveSurfaceToFileA BMP");
        }
        ::testing::internal::CaptureStderr();
        const HRESULT hr = D3DXSaveTextureToFileA(target.c_str(), D3DXIFF_PNG, texture_, nullptr);
        expect_clean_failure(hr, ::testing::internal::GetCapturedStderr(), target, "D3DXSaveTextureToFileA PNG");
    }
    EXPECT_FALSE(exists(dir_ + "/" + kNewName));
}

// The codec-level writer: IoError whose message names the path and the errno text.
TEST_P(OutputSafety, WriteFileAtomicFailsCleanly)
{
    const std::vector<uint8_t> big(256 * 1024, 0xA5);
    for (const char *name : {kNewName, kExistingName}) {
        const std::string target = dir_ + "/" + name;
        const d3dx_compat::ImageStatus st = d3dx_compat::write_file_atomic(target, big.data(), big.size());
        EXPECT_EQ(st.code, d3dx_compat::ImageStatus::IoError) << target;
        EXPECT_NE(st.message.find(target), std::string::npos) << st.message;
        EXPECT_NE(st.message.find(std::strerror(errno_of(GetParam()))), std::string::npos) << st.message;
        EXPECT_EQ(entries(dir_), std::vector<std::string>{kExistingName});
        EXPECT_TRUE(slurp(existing()) == existing_bytes_);
    }
}

// Positive control: the same destination takes a save once it can (so the
// failures above come from the full / read-only / limited write, not from the
// test's setup), and the save replaces the existing file whole.
TEST_P(OutputSafety, ControlSaveSucceedsWhenItFits)
{
    IDirect3DSurface8 *small = nullptr;
    ASSERT_EQ(dev_->CreateImageSurface(4, 4, D3DFMT_A8R8G8B8, &small), D3D_OK);
    D3DLOCKED_RECT lr;
    ASSERT_EQ(small->LockRect(&lr, nullptr, 0), D3D_OK);
    fill_noise(lr, 4, 4, 99u);
    small->UnlockRect();
    if (GetParam() == Scenario::ReadOnlyMount) {
        // Read-only refuses even a tiny file; remount writable for the control.
        ::testing::internal::CaptureStderr();
        const HRESULT hr = D3DXSaveSurfaceToFileA(existing().c_str(), D3DXIFF_PNG, small, nullptr, nullptr);
        expect_clean_failure(hr, ::testing::internal::GetCapturedStderr(), existing(), "small PNG, read-only");
        ASSERT_EQ(::mount(nullptr, dir_.c_str(), nullptr, MS_REMOUNT | MS_NOSUID | MS_NODEV, nullptr), 0)
            << std::strerror(errno);
    }
    // 4x4 PNG (well under 4 KiB and 64 KiB) fits on the full tmpfs and under the limit.
    EXPECT_EQ(D3DXSaveSurfaceToFileA(existing().c_str(), D3DXIFF_PNG, small, nullptr, nullptr), D3D_OK);
    small->Release();
    EXPECT_EQ(entries(dir_), std::vector<std::string>{kExistingName});
    d3dx_compat::ImageRgba8 back;
    d3dx_compat::ImageFileInfo info;
    ASSERT_TRUE(d3dx_compat::decode_image_file(existing(), &back, &info).ok());
    EXPECT_EQ(back.width, 4u);
    // And the big one is what does not fit (not, say, every second write).
    if (GetParam() != Scenario::ReadOnlyMount) {
        ::testing::internal::CaptureStderr();
        const std::string keep = slurp(existing());
        const HRESULT hr = D3DXSaveSurfaceToFileA(existing().c_str(), D3DXIFF_PNG, surface_, nullptr, nullptr);
        const std::string err = ::testing::internal::GetCapturedStderr();
        EXPECT_EQ(hr, E_FAIL) << err;
        EXPECT_TRUE(slurp(existing()) == keep);
        EXPECT_EQ(entries(dir_), std::vector<std::string>{kExistingName});
    }
}

INSTANTIATE_TEST_SUITE_P(Scenarios, OutputSafety,
                         ::testing::Values(Scenario::ReadOnlyMount, Scenario::FullDisk, Scenario::FileSizeLimit),
                         [](const ::testing::TestParamInfo<Scenario> &i) { return std::string(name_of(i.param)); });

}  // namespace
