// Hostile files for the image module under the D3DX texture-file
// functions: what write_file_atomic replaces, what read_file_bytes reads, and
// the decode budget.
//  - Targets that are not regular files (a FIFO, a directory, a device node made
//    with mknod - root only, else skipped with the reason - and a symlink to
//    one) are refused with BadTarget naming the path and what it is, and stay
//    what they were. Mutation: drop the S_ISREG check -> the FIFO / device node
//    is replaced by a regular file and TargetsThatAreNotRegularFilesAreRefused fails.
//  - A symlink is written through: the link stays, its target gets the bytes.
//    Mutation: rename onto the given path instead of the resolved one -> the
//    link becomes a file (WritesThroughSymlinks fails).
//  - An existing file keeps its mode and owner. Mutation: drop the fchmod /
//    fchown -> 0600 comes back 0644 / the owner becomes root (KeepsModeAndOwner).
//  - Reads of a FIFO, a directory or a device node are refused at once: no
//    blocking on a FIFO without a writer (the read runs in a child process with
//    an alarm as a watchdog against a hang, never as a measurement). Mutation:
//    drop O_NONBLOCK -> the child blocks in open(2), the alarm kills it and
//    ReadsRefuseNonRegularFiles fails; drop the S_ISREG check -> the device node
//    reads as an empty file (a different message).
//  - Files over kMaxImageFileBytes are refused before reading (a sparse file).
//    Mutation: the old 1 GiB limit -> the sparse file is read (BadData "not a
//    PNG"), ReadsAreBoundedBySize fails.
//  - Decodes over kMaxDecodedBytes (256 MiB of RGBA8) are refused after the
//    header with a message naming the size and the budget; probe_image still
//    reports the size. Mutation: drop check_decode_budget -> the 8193x8192
//    PNG/BMP decode (BadData for the PNG's missing rows / success for the BMP),
//    DecodeBudgetRefusesLargeImages fails.
#include "image_codec.h"
#include "peak_rss.h"

#include <gtest/gtest.h>
#include <png.h>

#include <cerrno>
#include <csetjmp>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <fcntl.h>
#include <malloc.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

namespace d3dx_compat {
namespace {

using Bytes = std::vector<uint8_t>;

class HostileFiles : public ::testing::Test {
protected:
    void SetUp() override
    {
        std::string templ = ::testing::TempDir() + "d3dx_hostile_XXXXXX";
        ASSERT_NE(::mkdtemp(&templ[0]), nullptr) << std::strerror(errno);
        dir_ = templ;
    }
    void TearDown() override
    {
        if (!dir_.empty()) std::system(("rm -rf '" + dir_ + "'").c_str());
    }
    static std::string slurp(const std::string &path)
    {
        std::ifstream f(path, std::ios::binary);
        return std::string(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
    }
    static mode_t lmode(const std::string &path)
    {
        struct stat st;
        return ::lstat(path.c_str(), &st) == 0 ? st.st_mode : 0;
    }
    static std::vector<std::string> entries(const std::string &d)
    {
        std::vector<std::string> names;
        const std::string cmd = "ls -A '" + d + "'";
        if (FILE *p = ::popen(cmd.c_str(), "r")) {
            char line[512];
            while (std::fgets(line, sizeof line, p)) {
                std::string s(line);
                if (!s.empty() && s.back() == '\n') s.pop_back();
                names.push_back(s);
            }
            ::pclose(p);
        }
        return names;
    }
    std::string dir_;
};

// A refused write: BadTarget, the message names the path and the kind, the
// target is unchanged and no temporary file is left in `d`.
void expect_refused(const std::string &path, const char *kind, const std::vector<std::string> &before,
                    const std::vector<std::string> &after)
{
    const ImageStatus st = write_file_atomic(path, "PNG?", 4);
    EXPECT_EQ(st.code, ImageStatus::BadTarget) << path << ": " << st.message;
    EXPECT_NE(st.message.find(path), std::string::npos) << st.message;
    EXPECT_NE(st.message.find(kind), std::string::npos) << st.message;
    EXPECT_NE(st.message.find("not a regular file"), std::string::npos) << st.message;
    EXPECT_EQ(before, after);
}

TEST_F(HostileFiles, TargetsThatAreNotRegularFilesAreRefused)
{
    const std::string fifo = dir_ + "/fifo", sub = dir_ + "/sub", link = dir_ + "/to_fifo";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0) << std::strerror(errno);
    ASSERT_EQ(::mkdir(sub.c_str(), 0755), 0);
    ASSERT_EQ(::symlink("fifo", link.c_str()), 0);
    const std::vector<std::string> before = entries(dir_);

    const ImageStatus st = write_file_atomic(fifo, "PNG?", 4);
    EXPECT_EQ(st.code, ImageStatus::BadTarget) << st.message;
    EXPECT_NE(st.message.find(fifo), std::string::npos) << st.message;
    EXPECT_NE(st.message.find("a FIFO"), std::string::npos) << st.message;
    EXPECT_TRUE(S_ISFIFO(lmode(fifo)));

    const ImageStatus sd = write_file_atomic(sub, "PNG?", 4);
    EXPECT_EQ(sd.code, ImageStatus::BadTarget) << sd.message;
    EXPECT_NE(sd.message.find("a directory"), std::string::npos) << sd.message;
    EXPECT_TRUE(S_ISDIR(lmode(sub)));
    EXPECT_TRUE(entries(sub).empty());

    // Through a symlink: the link's target is what counts; both are named.
    const ImageStatus sl = write_file_atomic(link, "PNG?", 4);
    EXPECT_EQ(sl.code, ImageStatus::BadTarget) << sl.message;
    EXPECT_NE(sl.message.find(link), std::string::npos) << sl.message;
    EXPECT_NE(sl.message.find(fifo), std::string::npos) << sl.message;
    EXPECT_TRUE(S_ISLNK(lmode(link)));
    EXPECT_TRUE(S_ISFIFO(lmode(fifo)));
    EXPECT_EQ(entries(dir_), before);  // no temporary left, nothing replaced
}

TEST_F(HostileFiles, DeviceNodeTargetIsRefused)
{
    // Our own node for the null device (1, 3) in the temporary directory.
    const std::string node = dir_ + "/null";
    if (::mknod(node.c_str(), S_IFCHR | 0666, makedev(1, 3)) != 0)
        GTEST_SKIP() << "cannot mknod a character device (" << std::strerror(errno)
                     << "; needs root / CAP_MKNOD); the FIFO case covers the check without it";
    const std::vector<std::string> before = entries(dir_);
    expect_refused(node, "a character device", before, entries(dir_));
    EXPECT_TRUE(S_ISCHR(lmode(node)));
    struct stat st;
    ASSERT_EQ(::stat(node.c_str(), &st), 0);
    EXPECT_EQ(st.st_rdev, makedev(1, 3));
}

TEST_F(HostileFiles, WritesThroughSymlinks)
{
    const std::string target = dir_ + "/target.png", link = dir_ + "/link.png", chain = dir_ + "/chain.png";
    ASSERT_TRUE(write_file_atomic(target, "old", 3).ok());
    ASSERT_EQ(::symlink("target.png", link.c_str()), 0);  // relative, as ln -s makes them
    ASSERT_EQ(::symlink(link.c_str(), chain.c_str()), 0);  // absolute, to another link

    ImageStatus st = write_file_atomic(link, "new", 3);
    ASSERT_TRUE(st.ok()) << st.message;
    EXPECT_TRUE(S_ISLNK(lmode(link)));
    EXPECT_EQ(slurp(target), "new");

    st = write_file_atomic(chain, "newer", 5);
    ASSERT_TRUE(st.ok()) << st.message;
    EXPECT_TRUE(S_ISLNK(lmode(chain)));
    EXPECT_TRUE(S_ISLNK(lmode(link)));
    EXPECT_EQ(slurp(target), "newer");

    // A symlink into another directory: the temporary goes beside the target.
    const std::string other = dir_ + "/other";
    ASSERT_EQ(::mkdir(other.c_str(), 0755), 0);
    const std::string far_link = dir_ + "/far.png";
    ASSERT_EQ(::symlink("other/far_target.png", far_link.c_str()), 0);  // dangling: creates the target
    st = write_file_atomic(far_link, "far", 3);
    ASSERT_TRUE(st.ok()) << st.message;
    EXPECT_TRUE(S_ISLNK(lmode(far_link)));
    EXPECT_EQ(slurp(other + "/far_target.png"), "far");
    EXPECT_EQ(entries(other), std::vector<std::string>{"far_target.png"});
    EXPECT_EQ(entries(dir_), (std::vector<std::string>{"chain.png", "far.png", "link.png", "other", "target.png"}));

    // A loop is an error, not a hang.
    const std::string a = dir_ + "/loop_a", b = dir_ + "/loop_b";
    ASSERT_EQ(::symlink("loop_b", a.c_str()), 0);
    ASSERT_EQ(::symlink("loop_a", b.c_str()), 0);
    st = write_file_atomic(a, "x", 1);
    EXPECT_EQ(st.code, ImageStatus::IoError);
    EXPECT_NE(st.message.find(a), std::string::npos) << st.message;
    EXPECT_TRUE(S_ISLNK(lmode(a)));
}

TEST_F(HostileFiles, KeepsModeAndOwner)
{
    const mode_t old_umask = ::umask(022);
    const std::string secret = dir_ + "/secret.png", fresh = dir_ + "/fresh.png";
    ASSERT_TRUE(write_file_atomic(secret, "old", 3).ok());
    ASSERT_EQ(::chmod(secret.c_str(), 0600), 0);
    ASSERT_TRUE(write_file_atomic(secret, "new", 3).ok());
    struct stat st;
    ASSERT_EQ(::stat(secret.c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 07777, 0600u);
    EXPECT_EQ(slurp(secret), "new");

    ASSERT_EQ(::chmod(secret.c_str(), 0751), 0);  // odd bits survive too
    ASSERT_TRUE(write_file_atomic(secret, "again", 5).ok());
    ASSERT_EQ(::stat(secret.c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 07777, 0751u);

    ASSERT_TRUE(write_file_atomic(fresh, "n", 1).ok());  // a new file: 0666 & ~umask
    ASSERT_EQ(::stat(fresh.c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 07777, 0644u);
    ::umask(old_umask);

    if (::geteuid() != 0) {
        std::printf("owner part skipped: not root, cannot chown to another user\n");
        return;
    }
    ASSERT_EQ(::chown(secret.c_str(), 1234, 5678), 0) << std::strerror(errno);
    ASSERT_EQ(::chmod(secret.c_str(), 0640), 0);
    ASSERT_TRUE(write_file_atomic(secret, "owned", 5).ok());
    ASSERT_EQ(::stat(secret.c_str(), &st), 0);
    EXPECT_EQ(st.st_uid, 1234u);
    EXPECT_EQ(st.st_gid, 5678u);
    EXPECT_EQ(st.st_mode & 07777, 0640u);
    EXPECT_EQ(slurp(secret), "owned");
}

TEST_F(HostileFiles, ReadsRefuseNonRegularFiles)
{
    const std::string fifo = dir_ + "/in.png";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0) << std::strerror(errno);
    // No writer ever opens the FIFO: a blocking open(2) would wait forever. The
    // alarm only turns such a hang into a failure (SIGALRM kills the child).
    EXPECT_EXIT(
        {
            ::alarm(60);
            Bytes bytes;
            const ImageStatus st = read_file_bytes(fifo, &bytes);
            const bool good = st.code == ImageStatus::IoError && st.message.find(fifo) != std::string::npos &&
                              st.message.find("a FIFO") != std::string::npos;
            std::fprintf(stderr, "%s\n", st.message.c_str());
            std::_Exit(good ? 0 : 1);
        },
        ::testing::ExitedWithCode(0), "not a regular file");

    Bytes bytes;
    ImageStatus st = read_file_bytes(dir_, &bytes);
    EXPECT_EQ(st.code, ImageStatus::IoError);
    EXPECT_NE(st.message.find("a directory"), std::string::npos) << st.message;

    ImageRgba8 img;
    ImageFileInfo info;
    const std::string node = dir_ + "/zero.png";  // our own node for the zero device (1, 5)
    if (::mknod(node.c_str(), S_IFCHR | 0444, makedev(1, 5)) != 0) {
        std::printf("device-node part skipped: cannot mknod (%s; needs root / CAP_MKNOD)\n", std::strerror(errno));
        return;
    }
    st = decode_image_file(node, &img, &info);
    EXPECT_EQ(st.code, ImageStatus::IoError);
    EXPECT_NE(st.message.find(node), std::string::npos) << st.message;
    EXPECT_NE(st.message.find("a character device, not a regular file"), std::string::npos) << st.message;
    EXPECT_TRUE(img.pixels.empty());
}

TEST_F(HostileFiles, ReadsAreBoundedBySize)
{
    const std::string huge = dir_ + "/huge.png";  // sparse: no disk space used
    const int fd = ::open(huge.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0644);
    ASSERT_GE(fd, 0);
    ASSERT_EQ(::ftruncate(fd, static_cast<off_t>(kMaxImageFileBytes) + 1), 0) << std::strerror(errno);
    ::close(fd);
    Bytes bytes;
    const ImageStatus st = read_file_bytes(huge, &bytes);
    EXPECT_EQ(st.code, ImageStatus::BadData) << st.message;
    EXPECT_NE(st.message.find(huge), std::string::npos) << st.message;
    EXPECT_NE(st.message.find("over the 256 MiB limit"), std::string::npos) << st.message;
    EXPECT_TRUE(bytes.empty());
}

// --- the decode budget -------------------------------------------------------

void write_cb(png_structp png, png_bytep data, png_size_t n)
{
    Bytes *out = static_cast<Bytes *>(png_get_io_ptr(png));
    out->insert(out->end(), data, data + n);
}
void flush_cb(png_structp) {}

// No destructors between setjmp and return.
bool gray1_core(png_structp png, png_infop info, uint32_t w, uint32_t h, png_bytep row)
{
    if (setjmp(png_jmpbuf(png))) return false;
    png_set_IHDR(png, info, w, h, 1, PNG_COLOR_TYPE_GRAY, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
                 PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    for (uint32_t y = 0; y < h; ++y) png_write_row(png, row);
    png_write_end(png, nullptr);
    return true;
}

// A complete 1-bit grey PNG of w x h (black): small on disk, w*h*4 bytes decoded.
Bytes gray1_png(uint32_t w, uint32_t h)
{
    Bytes out, row((w + 7) / 8, 0);
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    png_infop info = png_create_info_struct(png);
    png_set_write_fn(png, &out, write_cb, flush_cb);
    const bool ok = gray1_core(png, info, w, h, row.data());
    png_destroy_write_struct(&png, &info);
    EXPECT_TRUE(ok);
    return out;
}

void put16(Bytes &v, uint32_t x)
{
    v.push_back(static_cast<uint8_t>(x));
    v.push_back(static_cast<uint8_t>(x >> 8));
}
void put32(Bytes &v, uint32_t x)
{
    put16(v, x & 0xFFFFu);
    put16(v, x >> 16);
}

// A complete 1-bit BMP of w x h (palette index 0 everywhere).
Bytes bmp1(uint32_t w, uint32_t h)
{
    const uint32_t stride = ((w + 31) / 32) * 4, offset = 14 + 40 + 8;
    Bytes v;
    v.push_back('B');
    v.push_back('M');
    put32(v, offset + stride * h);
    put32(v, 0);
    put32(v, offset);
    put32(v, 40);
    put32(v, w);
    put32(v, h);
    put16(v, 1);
    put16(v, 1);
    put32(v, 0);
    put32(v, stride * h);
    put32(v, 2835);
    put32(v, 2835);
    put32(v, 2);
    put32(v, 0);
    put32(v, 0x00000000u);  // palette: black, white
    put32(v, 0x00FFFFFFu);
    v.resize(offset + static_cast<size_t>(stride) * h, 0);
    return v;
}

TEST(DecodeBudget, RefusesImagesOverTheBudget)
{
    static_assert(kMaxDecodedBytes == 8192ull * 8192 * 4, "the budget is 8192x8192 RGBA8 = 256 MiB");
    struct Case {
        const char *kind;
        Bytes file;
    };
    const Case cases[] = {{"PNG", gray1_png(8193, 8192)}, {"BMP", bmp1(8193, 8192)}};
    for (const Case &c : cases) {
        ImageRgba8 img;
        ImageFileInfo info;
        const ImageStatus st = decode_image(c.file.data(), c.file.size(), &img, &info);
        EXPECT_EQ(st.code, ImageStatus::BadData) << c.kind << ": " << st.message;
        EXPECT_NE(st.message.find("8193x8192"), std::string::npos) << st.message;
        EXPECT_NE(st.message.find("over the 256 MiB decode budget"), std::string::npos) << st.message;
        EXPECT_TRUE(img.pixels.empty());
        // The header is still reported (D3DXGetImageInfoFromFile).
        ImageFileInfo probed;
        const ImageStatus ps = probe_image(c.file.data(), c.file.size(), &probed);
        EXPECT_TRUE(ps.ok()) << ps.message;
        EXPECT_EQ(probed.width, 8193u);
        EXPECT_EQ(probed.height, 8192u);
    }
}

TEST(DecodeBudget, AcceptsTallAndWideShapesWithinIt)
{
    // 16384 x 4096 = 64 Mi texels exactly: on the budget, decoded.
    const Bytes file = gray1_png(16384, 4096);
    ImageRgba8 img;
    ImageFileInfo info;
    const ImageStatus st = decode_image(file.data(), file.size(), &img, &info);
    ASSERT_TRUE(st.ok()) << st.message;
    EXPECT_EQ(img.pixels.size(), kMaxDecodedBytes);
    EXPECT_EQ(img.pixels[0], 0);
    EXPECT_EQ(img.pixels[3], 255);
}

// Decoding a BMP file holds the file, stb_image's buffer and our copy: the file
// is now freed once stb has decoded it. A 2048x2048 24-bit BMP (12 MiB file,
// 16 MiB decoded) must peak below 2.4 x the decoded size above the RSS before
// the call (VmHWM, reset through /proc/self/clear_refs). Measured 2.0x; 2.75x
// with the file kept to the end (mutation: drop the swap in bmp_decode -> fails).
// Skipped under ASan (its allocator keeps freed memory).
TEST_F(HostileFiles, BmpFileDecodePeaksAtTwiceTheImage)
{
#ifdef D3DX_TEST_UNDER_ASAN
    GTEST_SKIP() << "AddressSanitizer quarantines freed memory: peak RSS is not the program's";
#endif
    const uint32_t n = 2048, stride = n * 3;
    const std::string path = dir_ + "/big.bmp";
    {
        Bytes v;
        v.push_back('B');
        v.push_back('M');
        put32(v, 54 + stride * n);
        put32(v, 0);
        put32(v, 54);
        put32(v, 40);
        put32(v, n);
        put32(v, n);
        put16(v, 1);
        put16(v, 24);
        put32(v, 0);
        put32(v, stride * n);
        put32(v, 2835);
        put32(v, 2835);
        put32(v, 0);
        put32(v, 0);
        v.resize(54 + size_t(stride) * n);
        for (size_t i = 54; i < v.size(); ++i) v[i] = static_cast<uint8_t>(i * 7);
        ASSERT_TRUE(write_file_atomic(path, v.data(), v.size()).ok());
    }
    // glibc raises its mmap threshold after a large free (up to 32 MiB), after
    // which freed buffers of this size stay in the heap; a fixed threshold keeps
    // every buffer here mmap'ed, so a free is visible in the RSS.
    ::mallopt(M_MMAP_THRESHOLD, 1 << 20);
    const long before = d3dx_test::reset_peak_rss_kib();
    if (before < 0) GTEST_SKIP() << "cannot reset the peak RSS through /proc/self/clear_refs";
    ASSERT_GT(before, 0);
    ImageRgba8 img;
    ImageFileInfo info;
    const ImageStatus st = decode_image_file(path, &img, &info);
    ASSERT_TRUE(st.ok()) << st.message;
    const long peak = d3dx_test::peak_rss_kib();
    const double ratio = (peak - before) / (double(n) * n * 4 / 1024);
    std::printf("peak RSS growth %.2f x the decoded image (%ld KiB)\n", ratio, peak - before);
    EXPECT_LT(ratio, 2.4);
    EXPECT_EQ(img.pixels.size(), size_t(n) * n * 4);
}

}  // namespace
}  // namespace d3dx_compat
