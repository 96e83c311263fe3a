// Shared by the sample's GL tests that render many frames of a few scenes
// (test_exactness.cpp, test_knobs.cpp, test_multi.cpp): one MirrorApp per
// (file, scene kind, width, height), created on first use, released before main
// returns (OSMesa's exit-time teardown runs before static destructors).
#ifndef VCP_MIRROR_TESTS_APP_CACHE_H
#define VCP_MIRROR_TESTS_APP_CACHE_H

#include "app.h"
#include "drawing_available.h"

#include <gtest/gtest.h>

#include <map>
#include <memory>
#include <string>
#include <tuple>

namespace vcp_test {

using AppKey = std::tuple<std::string, int, UINT, UINT>; // (the test file's tag, its scene kind, w, h)

inline std::map<AppKey, std::unique_ptr<vcp::MirrorApp>> &apps_cache()
{
    static std::map<AppKey, std::unique_ptr<vcp::MirrorApp>> apps;
    return apps;
}

class ReleaseApps : public ::testing::Environment {
public:
    void TearDown() override { apps_cache().clear(); }
};
inline ::testing::Environment *const release_apps = ::testing::AddGlobalTestEnvironment(new ReleaseApps);

// The app for scene `kind` of the test file `tag` (each file numbers its own
// scene kinds) at w x h; make_scene() builds the scene the first time. nullptr
// with *why set where this machine cannot draw or the app cannot be created
// (the latter also fails the test).
template <class MakeScene>
vcp::MirrorApp *cached_app(const char *tag, int kind, UINT w, UINT h, MakeScene make_scene, std::string *why)
{
    *why = drawing_unavailable_reason();
    if (!why->empty()) return nullptr;
    auto &apps = apps_cache();
    const AppKey key(tag, kind, w, h);
    auto it = apps.find(key);
    if (it != apps.end()) return it->second.get();
    std::unique_ptr<vcp::MirrorApp> app(new vcp::MirrorApp(make_scene()));
    if (!app->create("", w, h)) {
        ADD_FAILURE() << "MirrorApp::create: " << app->error();
        *why = app->error();
        return nullptr;
    }
    vcp::MirrorApp *p = app.get();
    apps[key] = std::move(app);
    return p;
}

} // namespace vcp_test

#endif
