#pragma once
// The engine's offscreen renderer (app/COffscreenRenderer.h) for a render test: when the
// backend cannot be made here (no EGL), `skipReason` says why and the test skips on it
// (RTGI_REQUIRE_RENDERER); any other failure while building it fails the test.
//
//     TestRenderer r("gl", 64, 64);
//     RTGI_REQUIRE_RENDERER(r);
//     r->add(makeBox({1, 1, 1}));
//     r->camera().lookAt({0, 0, 3}, {0, 0, 0});
//     r->render({.method = ao::AOMethod::SSAO});
//     Image frame = toImage(r->frameImage());     // for compareToGolden
//
// Every error line the engine logs fails the test where the binary runs under the
// logged-error check (LoggedErrorCheck.h).
#include <memory>
#include <string>

#include "BuiltinBackends.h"
#include "ImageCompare.h"
#include "TestData.h"
#include "app/COffscreenRenderer.h"
#include "core/Error.h"

namespace rtgi::test {

struct TestRenderer {
    TestRenderer(const std::string& backend, std::uint32_t width, std::uint32_t height, bool debug = true) {
        registerBuiltinBackends();
        const OffscreenOptions o{.backend = backend, .width = width, .height = height, .debug = debug, .label = "test.frame"};
        render::BackendInstance made;
        try {
            made = createOffscreenBackend(o);
        } catch (const Error& e) {
            skipReason = "backend " + backend + " unavailable here: " + e.what();
            return;
        }
        renderer = std::make_unique<COffscreenRenderer>(std::move(made), o);
    }
    explicit operator bool() const { return renderer != nullptr; }
    COffscreenRenderer* operator->() { return renderer.get(); }
    COffscreenRenderer& operator*() { return *renderer; }

    std::unique_ptr<COffscreenRenderer> renderer;
    std::string skipReason;
};

#define RTGI_REQUIRE_RENDERER(r) \
    if (!(r)) RTGI_SKIP_MISSING() << (r).skipReason

// The golden comparison's image type from a readback.
inline Image toImage(const CImage& c) {
    Image img(c.width, c.height);
    img.pixels = c.pixels;
    return img;
}

} // namespace rtgi::test
