// Bookkeeping for the tests re-expressed from Wine's d3d8 suite (gtest names
// Wine_*): each test records the Wine test function it follows, and each check
// that meets a feature this project refuses by design records the refusal.
// scripts/conformance_table.py turns these properties (from
// --gtest_output=json) into the conformance table of docs/coverage.md.
#pragma once

#include <gtest/gtest.h>

#include <string>

namespace d3dx_compat_test {

// "device.c test_lockrect_invalid", "visual.c fog_test", "none" (a path Wine
// cannot test without shaders).
inline void wine_origin(const char *file, const char *function)
{
    ::testing::Test::RecordProperty("wine", std::string(file) + " " + function);
}

// Appends `what` to the test's property `key` (entries joined with " + ").
inline void wine_note(const char *key, const std::string &what)
{
    struct Note {
        const ::testing::TestInfo *owner = nullptr;
        std::string joined;
    };
    static Note notes[2];
    Note &n = notes[std::string(key) == "refused" ? 0 : 1];
    const ::testing::TestInfo *now = ::testing::UnitTest::GetInstance()->current_test_info();
    if (n.owner != now) {
        n.joined.clear();
        n.owner = now;
    }
    std::string w = what;  // ASCII without ';' (the table generator splits on it)
    for (char &c : w)
        if (c == ';') c = ',';
    if (n.joined.find(w) != std::string::npos) return;
    n.joined += (n.joined.empty() ? "" : " + ") + w;
    ::testing::Test::RecordProperty(key, n.joined);
}

// A check that meets a feature refused by design (the test asserts the
// D3DERR_INVALIDCALL and its message): "what: why".
inline void wine_refused(const std::string &what) { wine_note("refused", what); }

// A documented deviation from native (the test asserts this project's rule).
inline void wine_deviation(const std::string &what) { wine_note("deviation", what); }

} // namespace d3dx_compat_test
