// Peak-memory measurement for the memory tests: the process's RSS high-water
// mark (VmHWM) since a reset through /proc/self/clear_refs. Under ASan the
// allocator keeps freed memory, so D3DX_TEST_UNDER_ASAN tells the tests to skip.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <cstring>

#if defined(__SANITIZE_ADDRESS__)
#define D3DX_TEST_UNDER_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define D3DX_TEST_UNDER_ASAN 1
#endif
#endif

namespace d3dx_test {

// A "Vm...:" line of /proc/self/status in KiB, -1 when missing.
inline long status_kib(const char *key)
{
    FILE *f = std::fopen("/proc/self/status", "r");
    if (!f) return -1;
    char line[256];
    long v = -1;
    while (std::fgets(line, sizeof line, f))
        if (std::strncmp(line, key, std::strlen(key)) == 0) v = std::atol(line + std::strlen(key));
    std::fclose(f);
    return v;
}

// Resets the high-water mark to the current RSS and returns that RSS in KiB;
// -1 when the kernel does not offer the reset.
inline long reset_peak_rss_kib()
{
    FILE *clear = std::fopen("/proc/self/clear_refs", "w");
    if (!clear) return -1;
    const bool ok = std::fputs("5", clear) >= 0;
    if (std::fclose(clear) != 0 || !ok) return -1;
    return status_kib("VmRSS:");
}

inline long peak_rss_kib() { return status_kib("VmHWM:"); }

} // namespace d3dx_test
