// fuzz_image_file - D3DX's image decoding (d3dx_compat/src/d3dx/image_codec.h,
// the GL-free codec under D3DXCreateTextureFromFile / D3DXGetImageInfoFromFile)
// on mutated PNG / BMP bytes: from memory, and every 16th input also through a
// temporary file (decode_image_file). Checks:
//  - failure: code BadData (memory) / BadData or IoError (file), a non-empty
//    message, and the output image left empty (no partial state);
//  - success: kind Png or Bmp as sniffed, 1 <= width, height <= kMaxImageDimension,
//    pixels == width * height * 4 bytes, probe_image agrees on kind/size/alpha.
#include "image_codec.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include <unistd.h>

using namespace d3dx_compat;

namespace {

[[noreturn]] void fail(const char *what)
{
    std::fprintf(stderr, "fuzz_image_file: check failed: %s\n", what);
    std::abort();
}
#define CHECK(cond) \
    do {            \
        if (!(cond)) fail(#cond); \
    } while (0)

void check_result(const ImageStatus &st, const ImageRgba8 &img, const ImageFileInfo &info, const uint8_t *data,
                  size_t size, bool from_file)
{
    if (!st.ok()) {
        CHECK(!st.message.empty());
        CHECK(st.code == ImageStatus::BadData || (from_file && st.code == ImageStatus::IoError));
        CHECK(img.width == 0 && img.height == 0 && img.pixels.empty());
        return;
    }
    CHECK(info.kind == ImageFileKind::Png || info.kind == ImageFileKind::Bmp);
    CHECK(info.kind == sniff_image_kind(data, size));
    CHECK(img.width >= 1 && img.height >= 1);
    CHECK(img.width <= kMaxImageDimension && img.height <= kMaxImageDimension);
    CHECK(img.width == info.width && img.height == info.height);
    CHECK(img.pixels.size() == static_cast<size_t>(img.width) * img.height * 4u);
    ImageFileInfo probed;
    CHECK(probe_image(data, size, &probed).ok());
    CHECK(probed.kind == info.kind && probed.width == info.width && probed.height == info.height);
    CHECK(probed.has_alpha == info.has_alpha);
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    // The codec allocates width*height*4: cap what a mutated header may ask for by
    // keeping inputs small (a 16384^2 RGBA image is 1 GiB, over ASan's default budget).
    if (size > 256 * 1024) return 0;
    static unsigned counter = 0;
    {
        ImageFileInfo probe;
        (void)probe_image(data, size, &probe);
        (void)sniff_image_kind(data, size);
    }
    ImageRgba8 img;
    ImageFileInfo info;
    const ImageStatus st = decode_image(data, size, &img, &info);
    check_result(st, img, info, data, size, false);

    if ((counter++ & 15) == 0) {
        static const std::string path = "/tmp/fuzz_image_file." + std::to_string(getpid()) + ".img";
        FILE *f = std::fopen(path.c_str(), "wb");
        if (!f) std::abort();
        if (size && std::fwrite(data, 1, size, f) != size) std::abort();
        std::fclose(f);
        ImageRgba8 img2;
        ImageFileInfo info2;
        const ImageStatus st2 = decode_image_file(path, &img2, &info2);
        check_result(st2, img2, info2, data, size, true);
        CHECK(st2.ok() == st.ok());
        if (st.ok()) CHECK(img2.pixels == img.pixels);
        unlink(path.c_str());
    }
    return 0;
}
