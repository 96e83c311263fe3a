// Unit tests for image_codec: PNG/BMP decode and encode, corrupt input, atomic
// writes. Test images are generated here (raw libpng writes and hand-built BMPs).
#include "image_codec.h"

#include <gtest/gtest.h>
#include <png.h>

#include <cerrno>
#include <csetjmp>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include <dirent.h>
#include <sys/stat.h>
#include <unistd.h>

namespace d3dx_compat {
namespace {

using Bytes = std::vector<uint8_t>;

// --- generating PNGs of every colour type with libpng ------------------------

struct RawPngSpec {
    uint32_t width = 1;
    uint32_t height = 1;
    int color_type = PNG_COLOR_TYPE_RGB;
    int bit_depth = 8;
    bool interlace = false;
    std::vector<png_color> palette;
    std::vector<png_byte> trns_alpha;   // palette transparency
    bool trns_color = false;            // single transparent colour (grey/RGB)
    png_color_16 trns_value{};
    std::vector<Bytes> rows;            // packed scanlines exactly as PNG stores them
};

void raw_write_cb(png_structp png, png_bytep data, png_size_t n)
{
    Bytes *out = static_cast<Bytes *>(png_get_io_ptr(png));
    out->insert(out->end(), data, data + n);
}
void raw_flush_cb(png_structp) {}

// No destructors between setjmp and return.
bool raw_png_core(png_structp png, png_infop info, const RawPngSpec *s, png_bytepp rows)
{
    if (setjmp(png_jmpbuf(png))) return false;
    png_set_IHDR(png, info, s->width, s->height, s->bit_depth, s->color_type,
                 s->interlace ? PNG_INTERLACE_ADAM7 : PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
                 PNG_FILTER_TYPE_DEFAULT);
    if (!s->palette.empty())
        png_set_PLTE(png, info, s->palette.data(), static_cast<int>(s->palette.size()));
    if (!s->trns_alpha.empty())
        png_set_tRNS(png, info, s->trns_alpha.data(), static_cast<int>(s->trns_alpha.size()), nullptr);
    if (s->trns_color) png_set_tRNS(png, info, nullptr, 0, &s->trns_value);
    png_write_info(png, info);
    png_write_image(png, rows);
    png_write_end(png, nullptr);
    return true;
}

Bytes raw_png(const RawPngSpec &s)
{
    Bytes out;
    std::vector<png_bytep> rows;
    for (const Bytes &r : s.rows) rows.push_back(const_cast<png_bytep>(r.data()));
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    png_infop info = png_create_info_struct(png);
    png_set_write_fn(png, &out, raw_write_cb, raw_flush_cb);
    const bool ok = raw_png_core(png, info, &s, rows.data());
    png_destroy_write_struct(&png, &info);
    EXPECT_TRUE(ok);
    return out;
}

Bytes rgba_pixel(const ImageRgba8 &img, uint32_t x, uint32_t y)
{
    const uint8_t *p = img.row(y) + x * 4;
    return Bytes(p, p + 4);
}

ImageRgba8 decode_ok(const Bytes &file, ImageFileInfo *info = nullptr)
{
    ImageRgba8 img;
    ImageFileInfo local;
    const ImageStatus st = decode_image(file.data(), file.size(), &img, info ? info : &local);
    EXPECT_TRUE(st.ok()) << st.message;
    return img;
}

ImageRgba8 pattern(uint32_t w, uint32_t h)
{
    ImageRgba8 img;
    img.width = w;
    img.height = h;
    for (uint32_t y = 0; y < h; ++y)
        for (uint32_t x = 0; x < w; ++x)
            img.pixels.insert(img.pixels.end(), {static_cast<uint8_t>(x * 40 + 3), static_cast<uint8_t>(y * 70 + 5),
                                                 static_cast<uint8_t>((x * 13 + y * 29) & 255),
                                                 static_cast<uint8_t>(255 - x * 20 - y * 50)});
    return img;
}

// --- PNG -----------------------------------------------------------------------

TEST(ImageCodecPng, RoundTripRgba)
{
    const ImageRgba8 img = pattern(5, 3);
    Bytes file;
    ASSERT_TRUE(encode_png(img, true, &file).ok());
    EXPECT_EQ(sniff_image_kind(file.data(), file.size()), ImageFileKind::Png);
    ImageFileInfo info;
    const ImageRgba8 back = decode_ok(file, &info);
    EXPECT_EQ(info.kind, ImageFileKind::Png);
    EXPECT_EQ(info.width, 5u);
    EXPECT_EQ(info.height, 3u);
    EXPECT_TRUE(info.has_alpha);
    EXPECT_EQ(back.width, 5u);
    EXPECT_EQ(back.height, 3u);
    EXPECT_EQ(back.pixels, img.pixels);
}

// Mutation caught: writing the A byte into an RGB file, or not restoring alpha 255.
TEST(ImageCodecPng, RoundTripRgbIsOpaque)
{
    const ImageRgba8 img = pattern(4, 2);
    Bytes file;
    ASSERT_TRUE(encode_png(img, false, &file).ok());
    ImageFileInfo info;
    const ImageRgba8 back = decode_ok(file, &info);
    EXPECT_FALSE(info.has_alpha);
    ASSERT_EQ(back.pixels.size(), img.pixels.size());
    for (size_t i = 0; i < img.pixels.size(); ++i)
        EXPECT_EQ(back.pixels[i], (i % 4 == 3) ? 255 : img.pixels[i]) << i;
}

TEST(ImageCodecPng, Grey8)
{
    RawPngSpec s;
    s.width = 2;
    s.color_type = PNG_COLOR_TYPE_GRAY;
    s.rows = {{0x00, 0x80}};
    const ImageRgba8 img = decode_ok(raw_png(s));
    EXPECT_EQ(rgba_pixel(img, 0, 0), (Bytes{0, 0, 0, 255}));
    EXPECT_EQ(rgba_pixel(img, 1, 0), (Bytes{128, 128, 128, 255}));
}

// 16-bit channels are rounded: 0x10F0 / 257 = 16.87 -> 17.
// Mutation caught: png_set_strip_16 (keeps the high byte: 16).
TEST(ImageCodecPng, Grey16Rounds)
{
    RawPngSpec s;
    s.width = 2;
    s.color_type = PNG_COLOR_TYPE_GRAY;
    s.bit_depth = 16;
    s.rows = {{0x10, 0xF0, 0xFF, 0xFF}};
    const ImageRgba8 img = decode_ok(raw_png(s));
    EXPECT_EQ(rgba_pixel(img, 0, 0), (Bytes{17, 17, 17, 255}));
    EXPECT_EQ(rgba_pixel(img, 1, 0), (Bytes{255, 255, 255, 255}));
}

TEST(ImageCodecPng, GreyAlpha8)
{
    RawPngSpec s;
    s.color_type = PNG_COLOR_TYPE_GRAY_ALPHA;
    s.rows = {{0x40, 0x80}};
    ImageFileInfo info;
    const ImageRgba8 img = decode_ok(raw_png(s), &info);
    EXPECT_TRUE(info.has_alpha);
    EXPECT_EQ(rgba_pixel(img, 0, 0), (Bytes{64, 64, 64, 128}));
}

// Mutation caught: missing png_set_expand_gray_1_2_4_to_8 (1 would read as 1, not 255).
TEST(ImageCodecPng, Grey1Bit)
{
    RawPngSpec s;
    s.width = 3;
    s.color_type = PNG_COLOR_TYPE_GRAY;
    s.bit_depth = 1;
    s.rows = {{0xA0}};  // 1 0 1
    const ImageRgba8 img = decode_ok(raw_png(s));
    EXPECT_EQ(rgba_pixel(img, 0, 0), (Bytes{255, 255, 255, 255}));
    EXPECT_EQ(rgba_pixel(img, 1, 0), (Bytes{0, 0, 0, 255}));
    EXPECT_EQ(rgba_pixel(img, 2, 0), (Bytes{255, 255, 255, 255}));
}

// Mutation caught: ignoring tRNS on grey images (alpha would be 255).
TEST(ImageCodecPng, GreyTransparentColour)
{
    RawPngSpec s;
    s.width = 2;
    s.color_type = PNG_COLOR_TYPE_GRAY;
    s.trns_color = true;
    s.trns_value.gray = 0x20;
    s.rows = {{0x20, 0x21}};
    ImageFileInfo info;
    const ImageRgba8 img = decode_ok(raw_png(s), &info);
    EXPECT_TRUE(info.has_alpha);
    EXPECT_EQ(rgba_pixel(img, 0, 0)[3], 0);
    EXPECT_EQ(rgba_pixel(img, 1, 0), (Bytes{0x21, 0x21, 0x21, 255}));
}

TEST(ImageCodecPng, Rgb16AndRgba16)
{
    RawPngSpec s;
    s.color_type = PNG_COLOR_TYPE_RGB;
    s.bit_depth = 16;
    s.rows = {{0xFF, 0xFF, 0x00, 0x00, 0x80, 0x80}};
    EXPECT_EQ(rgba_pixel(decode_ok(raw_png(s)), 0, 0), (Bytes{255, 0, 128, 255}));
    s.color_type = PNG_COLOR_TYPE_RGB_ALPHA;
    s.rows = {{0x00, 0x00, 0xFF, 0xFF, 0x00, 0x00, 0x10, 0xF0}};
    EXPECT_EQ(rgba_pixel(decode_ok(raw_png(s)), 0, 0), (Bytes{0, 255, 0, 17}));
}

// Mutation caught: palette indices returned as grey, or palette alpha dropped.
TEST(ImageCodecPng, PaletteWithTransparency)
{
    RawPngSpec s;
    s.width = 3;
    s.color_type = PNG_COLOR_TYPE_PALETTE;
    s.palette = {{255, 0, 0}, {0, 255, 0}, {0, 0, 255}};
    s.trns_alpha = {0x80};  // entry 0 half transparent, the rest opaque
    s.rows = {{0, 1, 2}};
    ImageFileInfo info;
    const ImageRgba8 img = decode_ok(raw_png(s), &info);
    EXPECT_TRUE(info.has_alpha);
    EXPECT_EQ(rgba_pixel(img, 0, 0), (Bytes{255, 0, 0, 128}));
    EXPECT_EQ(rgba_pixel(img, 1, 0), (Bytes{0, 255, 0, 255}));
    EXPECT_EQ(rgba_pixel(img, 2, 0), (Bytes{0, 0, 255, 255}));
}

TEST(ImageCodecPng, Palette4Bit)
{
    RawPngSpec s;
    s.width = 2;
    s.color_type = PNG_COLOR_TYPE_PALETTE;
    s.bit_depth = 4;
    s.palette = {{1, 2, 3}, {4, 5, 6}};
    s.rows = {{0x10}};
    ImageFileInfo info;
    const ImageRgba8 img = decode_ok(raw_png(s), &info);
    EXPECT_FALSE(info.has_alpha);
    EXPECT_EQ(rgba_pixel(img, 0, 0), (Bytes{4, 5, 6, 255}));
    EXPECT_EQ(rgba_pixel(img, 1, 0), (Bytes{1, 2, 3, 255}));
}

// Mutation caught: missing png_set_interlace_handling (only pass 1 decoded).
TEST(ImageCodecPng, InterlacedMatchesPlain)
{
    RawPngSpec s;
    s.width = 9;
    s.height = 9;
    s.color_type = PNG_COLOR_TYPE_RGB;
    for (uint32_t y = 0; y < 9; ++y) {
        Bytes r;
        for (uint32_t x = 0; x < 9; ++x) r.insert(r.end(), {uint8_t(x * 25), uint8_t(y * 25), uint8_t(x ^ y)});
        s.rows.push_back(r);
    }
    const ImageRgba8 plain = decode_ok(raw_png(s));
    s.interlace = true;
    const ImageRgba8 inter = decode_ok(raw_png(s));
    EXPECT_EQ(plain.pixels, inter.pixels);
    EXPECT_EQ(rgba_pixel(inter, 8, 7), (Bytes{200, 175, 15, 255}));
}

TEST(ImageCodecPng, ProbeReadsHeaderOnly)
{
    Bytes file;
    ASSERT_TRUE(encode_png(pattern(7, 2), false, &file).ok());
    const std::string text(file.begin(), file.end());
    file.resize(text.find("IDAT") + 4);  // headers up to the first IDAT chunk's name: enough to probe
    ImageFileInfo info;
    ASSERT_TRUE(probe_image(file.data(), file.size(), &info).ok());
    EXPECT_EQ(info.width, 7u);
    EXPECT_EQ(info.height, 2u);
    EXPECT_FALSE(info.has_alpha);
}

// --- corrupt PNG ----------------------------------------------------------------

// Every truncation of a real PNG is an error, never a crash or a partial image.
TEST(ImageCodecPng, TruncatedAtEveryLengthFails)
{
    Bytes file;
    ASSERT_TRUE(encode_png(pattern(16, 16), true, &file).ok());
    for (size_t len = 0; len < file.size(); ++len) {
        ImageRgba8 img;
        ImageFileInfo info;
        const ImageStatus st = decode_image(file.data(), len, &img, &info);
        EXPECT_EQ(st.code, ImageStatus::BadData) << "length " << len;
        EXPECT_FALSE(st.message.empty());
        EXPECT_TRUE(img.pixels.empty()) << "length " << len;
    }
}

// Mutation caught: CRC checking disabled (png_set_crc_action ... NO_CRC).
TEST(ImageCodecPng, CorruptIdatFails)
{
    Bytes file;
    ASSERT_TRUE(encode_png(pattern(8, 8), true, &file).ok());
    const std::string s(file.begin(), file.end());
    const size_t idat = s.find("IDAT");
    ASSERT_NE(idat, std::string::npos);
    file[idat + 6] ^= 0x55;
    ImageRgba8 img;
    ImageFileInfo info;
    const ImageStatus st = decode_image(file.data(), file.size(), &img, &info);
    EXPECT_EQ(st.code, ImageStatus::BadData);
    EXPECT_EQ(st.message.rfind("PNG: ", 0), 0u) << st.message;
}

TEST(ImageCodecPng, GarbageAfterSignatureFails)
{
    Bytes file = {0x89, 'P', 'N', 'G', 0x0D, 0x0A, 0x1A, 0x0A};
    for (int i = 0; i < 200; ++i) file.push_back(static_cast<uint8_t>(i * 37 + 11));
    ImageRgba8 img;
    ImageFileInfo info;
    EXPECT_EQ(decode_image(file.data(), file.size(), &img, &info).code, ImageStatus::BadData);
}

TEST(ImageCodec, WrongMagicAndEmpty)
{
    const Bytes jpeg = {0xFF, 0xD8, 0xFF, 0xE0, 0, 0x10, 'J', 'F', 'I', 'F', 0};
    ImageRgba8 img;
    ImageFileInfo info;
    ImageStatus st = decode_image(jpeg.data(), jpeg.size(), &img, &info);
    EXPECT_EQ(st.code, ImageStatus::BadData);
    EXPECT_NE(st.message.find("not a PNG or BMP"), std::string::npos) << st.message;
    st = decode_image(nullptr, 0, &img, &info);
    EXPECT_EQ(st.code, ImageStatus::BadData);
    EXPECT_EQ(st.message, "empty file");
}

// --- BMP ------------------------------------------------------------------------

void put_le(Bytes &b, uint32_t v, int n)
{
    for (int i = 0; i < n; ++i) b.push_back(static_cast<uint8_t>(v >> (8 * i)));
}

// A BITMAPINFOHEADER BMP around already laid-out pixel rows (file order).
Bytes make_bmp(int32_t width, int32_t height, uint16_t bpp, const Bytes &pixel_rows, uint32_t compression = 0)
{
    Bytes b = {'B', 'M'};
    put_le(b, 54 + static_cast<uint32_t>(pixel_rows.size()), 4);
    put_le(b, 0, 4);
    put_le(b, 54, 4);
    put_le(b, 40, 4);
    put_le(b, static_cast<uint32_t>(width), 4);
    put_le(b, static_cast<uint32_t>(height), 4);
    put_le(b, 1, 2);
    put_le(b, bpp, 2);
    put_le(b, compression, 4);
    put_le(b, static_cast<uint32_t>(pixel_rows.size()), 4);
    put_le(b, 2835, 4);
    put_le(b, 2835, 4);
    put_le(b, 0, 4);
    put_le(b, 0, 4);
    b.insert(b.end(), pixel_rows.begin(), pixel_rows.end());
    return b;
}

// 3x2, 24-bit: rows are BGR, padded to 12 bytes.
const Bytes kTopRow24 = {0, 0, 255, 0, 255, 0, 255, 0, 0, 0, 0, 0};         // red, green, blue
const Bytes kBottomRow24 = {255, 255, 255, 0, 0, 0, 30, 20, 10, 0, 0, 0};   // white, black, (10,20,30)

void expect_3x2(const ImageRgba8 &img)
{
    ASSERT_EQ(img.width, 3u);
    ASSERT_EQ(img.height, 2u);
    EXPECT_EQ(rgba_pixel(img, 0, 0), (Bytes{255, 0, 0, 255}));
    EXPECT_EQ(rgba_pixel(img, 1, 0), (Bytes{0, 255, 0, 255}));
    EXPECT_EQ(rgba_pixel(img, 2, 0), (Bytes{0, 0, 255, 255}));
    EXPECT_EQ(rgba_pixel(img, 0, 1), (Bytes{255, 255, 255, 255}));
    EXPECT_EQ(rgba_pixel(img, 1, 1), (Bytes{0, 0, 0, 255}));
    EXPECT_EQ(rgba_pixel(img, 2, 1), (Bytes{10, 20, 30, 255}));
}

// Mutation caught: returning file row order (bottom-up) instead of top-down,
// ignoring the row padding, or reading BGR as RGB.
TEST(ImageCodecBmp, BottomUp24)
{
    Bytes rows = kBottomRow24;
    rows.insert(rows.end(), kTopRow24.begin(), kTopRow24.end());
    ImageFileInfo info;
    expect_3x2(decode_ok(make_bmp(3, 2, 24, rows), &info));
    EXPECT_EQ(info.kind, ImageFileKind::Bmp);
    EXPECT_FALSE(info.has_alpha);
}

// Mutation caught: ignoring the sign of biHeight (top-down files come out flipped).
TEST(ImageCodecBmp, TopDown24)
{
    Bytes rows = kTopRow24;
    rows.insert(rows.end(), kBottomRow24.begin(), kBottomRow24.end());
    ImageFileInfo info;
    expect_3x2(decode_ok(make_bmp(3, -2, 24, rows), &info));
    EXPECT_EQ(info.height, 2u);
}

TEST(ImageCodecBmp, ThirtyTwoBitKeepsAlpha)
{
    const Bytes rows = {30, 20, 10, 128, 0, 0, 255, 255};  // 2x1: (10,20,30,128), red
    ImageFileInfo info;
    const ImageRgba8 img = decode_ok(make_bmp(2, 1, 32, rows), &info);
    EXPECT_TRUE(info.has_alpha);
    EXPECT_EQ(rgba_pixel(img, 0, 0), (Bytes{10, 20, 30, 128}));
    EXPECT_EQ(rgba_pixel(img, 1, 0), (Bytes{255, 0, 0, 255}));
}

TEST(ImageCodecBmp, RoundTrip24And32)
{
    const ImageRgba8 img = pattern(3, 3);  // odd width: row padding
    Bytes file;
    ASSERT_TRUE(encode_bmp(img, false, &file).ok());
    EXPECT_EQ(file.size(), 54u + 12u * 3u);
    EXPECT_EQ(file[28], 24);
    ImageRgba8 back = decode_ok(file);
    for (size_t i = 0; i < img.pixels.size(); ++i)
        EXPECT_EQ(back.pixels[i], (i % 4 == 3) ? 255 : img.pixels[i]) << i;

    ASSERT_TRUE(encode_bmp(img, true, &file).ok());
    EXPECT_EQ(file.size(), 54u + 12u * 3u);
    EXPECT_EQ(file[28], 32);
    back = decode_ok(file);
    EXPECT_EQ(back.pixels, img.pixels);
}

// stb_image would zero-fill these; our header check must reject them.
TEST(ImageCodecBmp, TruncatedFails)
{
    Bytes file;
    ASSERT_TRUE(encode_bmp(pattern(4, 4), false, &file).ok());
    for (size_t len : {size_t(0), size_t(1), size_t(2), size_t(14), size_t(30), size_t(53), size_t(54),
                       size_t(60), file.size() - 1}) {
        ImageRgba8 img;
        ImageFileInfo info;
        const ImageStatus st = decode_image(file.data(), len, &img, &info);
        EXPECT_EQ(st.code, ImageStatus::BadData) << "length " << len;
        EXPECT_TRUE(img.pixels.empty());
    }
}

TEST(ImageCodecBmp, UnsupportedOrBadHeaderFails)
{
    const Bytes rows(16, 0);
    struct Case {
        Bytes file;
        const char *what;
    } cases[] = {
        {make_bmp(4, 4, 8, rows, 1), "compression"},  // RLE8
        {make_bmp(0, 4, 24, rows), "dimensions"},
        {make_bmp(4, 0, 24, rows), "dimensions"},
        {make_bmp(2, 2, 7, rows), "bit depth"},
        {make_bmp(100000, 1, 24, rows), "dimensions"},
    };
    for (const Case &c : cases) {
        ImageRgba8 img;
        ImageFileInfo info;
        const ImageStatus st = decode_image(c.file.data(), c.file.size(), &img, &info);
        EXPECT_EQ(st.code, ImageStatus::BadData) << c.what;
        EXPECT_NE(st.message.find(c.what), std::string::npos) << st.message;
    }
}

// --- files and atomic writes -------------------------------------------------------

class ImageFiles : public ::testing::Test {
protected:
    void SetUp() override
    {
        std::string templ = ::testing::TempDir() + "d3dx_image_XXXXXX";
        ASSERT_NE(::mkdtemp(&templ[0]), nullptr) << std::strerror(errno);
        dir_ = templ;
    }
    void TearDown() override
    {
        if (!dir_.empty()) std::system(("rm -rf '" + dir_ + "'").c_str());
    }
    std::vector<std::string> entries(const std::string &d) const
    {
        std::vector<std::string> names;
        if (DIR *h = ::opendir(d.c_str())) {
            while (dirent *e = ::readdir(h))
                if (std::strcmp(e->d_name, ".") && std::strcmp(e->d_name, "..")) names.push_back(e->d_name);
            ::closedir(h);
        }
        return names;
    }
    static std::string slurp(const std::string &path)
    {
        std::ifstream f(path, std::ios::binary);
        return std::string(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
    }
    std::string dir_;
};

TEST_F(ImageFiles, MissingFileIsIoError)
{
    ImageRgba8 img;
    ImageFileInfo info;
    const ImageStatus st = decode_image_file(dir_ + "/nope.png", &img, &info);
    EXPECT_EQ(st.code, ImageStatus::IoError);
    EXPECT_NE(st.message.find("nope.png"), std::string::npos) << st.message;
    EXPECT_EQ(decode_image_file(dir_, &img, &info).code, ImageStatus::IoError);  // a directory
}

TEST_F(ImageFiles, WriteThenDecodeFile)
{
    Bytes file;
    ASSERT_TRUE(encode_png(pattern(3, 2), true, &file).ok());
    const std::string path = dir_ + "/a.png";
    ASSERT_TRUE(write_file_atomic(path, file.data(), file.size()).ok());
    ImageRgba8 img;
    ImageFileInfo info;
    ASSERT_TRUE(decode_image_file(path, &img, &info).ok());
    EXPECT_EQ(img.pixels, pattern(3, 2).pixels);
    EXPECT_EQ(entries(dir_), std::vector<std::string>{"a.png"});  // no temporary left behind

    // A corrupt file on disk names the path and the problem.
    ASSERT_TRUE(write_file_atomic(path, file.data(), 20).ok());
    const ImageStatus st = decode_image_file(path, &img, &info);
    EXPECT_EQ(st.code, ImageStatus::BadData);
    EXPECT_NE(st.message.find("a.png"), std::string::npos) << st.message;
}

TEST_F(ImageFiles, AtomicOverwriteReplacesWholeFile)
{
    const std::string path = dir_ + "/out.bin";
    ASSERT_TRUE(write_file_atomic(path, "a long first version", 20).ok());
    ASSERT_TRUE(write_file_atomic(path, "short", 5).ok());
    EXPECT_EQ(slurp(path), "short");
    EXPECT_EQ(entries(dir_).size(), 1u);
}

TEST_F(ImageFiles, FailureLeavesExistingFileUntouched)
{
    const std::string path = dir_ + "/keep.bin";
    ASSERT_TRUE(write_file_atomic(path, "original", 8).ok());
    const ImageStatus st = write_file_atomic(path, "replacement", 11, AtomicWriteFault::AfterTempWrite);
    EXPECT_EQ(st.code, ImageStatus::IoError);
    EXPECT_NE(st.message.find("keep.bin"), std::string::npos) << st.message;
    EXPECT_EQ(slurp(path), "original");
    EXPECT_EQ(entries(dir_), std::vector<std::string>{"keep.bin"});  // temporary removed
}

TEST_F(ImageFiles, FailureLeavesNoPartialFile)
{
    const std::string fresh = dir_ + "/fresh.bin";
    EXPECT_EQ(write_file_atomic(fresh, "data", 4, AtomicWriteFault::AfterTempWrite).code, ImageStatus::IoError);
    EXPECT_TRUE(entries(dir_).empty());

    // Missing directory: nothing can be created.
    EXPECT_EQ(write_file_atomic(dir_ + "/no/such/dir/x.png", "data", 4).code, ImageStatus::IoError);
    EXPECT_TRUE(entries(dir_).empty());

    // The destination is a directory: refused before any temporary is written
    // (BadTarget, as for every non-regular file; hostile_files_test.cpp).
    ASSERT_EQ(::mkdir((dir_ + "/sub").c_str(), 0755), 0);
    EXPECT_EQ(write_file_atomic(dir_ + "/sub", "data", 4).code, ImageStatus::BadTarget);
    EXPECT_EQ(entries(dir_), std::vector<std::string>{"sub"});
    EXPECT_TRUE(entries(dir_ + "/sub").empty());

    EXPECT_EQ(write_file_atomic("", "data", 4).code, ImageStatus::IoError);
    EXPECT_EQ(write_file_atomic(dir_ + "/", "data", 4).code, ImageStatus::IoError);
}

TEST_F(ImageFiles, UnwritableDirectory)
{
    if (::geteuid() == 0) GTEST_SKIP() << "running as root: directory permissions do not apply";
    const std::string ro = dir_ + "/ro";
    ASSERT_EQ(::mkdir(ro.c_str(), 0555), 0);
    EXPECT_EQ(write_file_atomic(ro + "/x.png", "data", 4).code, ImageStatus::IoError);
    EXPECT_TRUE(entries(ro).empty());
    ::chmod(ro.c_str(), 0755);
}

}  // namespace
}  // namespace d3dx_compat
