// A box on a floor under one light, rendered headless (no display needed) with screen-space
// ambient occlusion and saved as the PNG named by the first argument; the second names the
// backend: gl (EGL, the default) or vulkan, where the package was built with it.
#include <cstdio>
#include <exception>
#include <string>

#include "BuiltinBackends.h"
#include "app/COffscreenRenderer.h"
#include "scene/MeshData.h"

int main(int argc, char** argv) try {
    if (argc != 2 && argc != 3) return std::fprintf(stderr, "usage: rtgi-minimal OUT.png [gl|vulkan]\n"), 2;
    rtgi::registerBuiltinBackends();
    // RTGI_DATA_DIR (from rtgi::rtgi): the installed package's shaders and scenes.
    rtgi::COffscreenRenderer r({.backend = argc == 3 ? argv[2] : "gl", .width = 320, .height = 240, .dataDir = RTGI_DATA_DIR});
    r.add(rtgi::makePlane(8, 8, 1));
    r.add(rtgi::makeBox({1, 1, 1}), {0, 0.5f, 0});
    r.scene().lights().push_back({.name = "lamp", .position = {2, 5, 3}});
    r.camera().setPerspective(glm::radians(50.0f), 0.1f, 50.0f);
    r.camera().lookAt({0, 1.6f, 3}, {0, 0.4f, 0});
    r.render({.method = rtgi::ao::AOMethod::SSAO, .samples = 32, .radius = 0.8f, .blur = true, .aoOnAllLight = true});
    r.writeFrame(argv[1]);
    return 0;
} catch (const std::exception& e) {
    std::fprintf(stderr, "rtgi-minimal: %s\n", e.what());
    return 1;
}
