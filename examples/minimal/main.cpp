// A box on a floor under one light, rendered headless (EGL, no display needed) with
// screen-space ambient occlusion and saved as the PNG named by the first argument.
#include <cstdio>
#include <exception>
#include <vector>

#include "BuiltinBackends.h"
#include "ao/CAORenderer.h"
#include "app/ImageFile.h"
#include "core/ImageRows.h"
#include "render/BackendRegistry.h"
#include "render/CRenderContext.h"
#include "scene/CMesh.h"
#include "scene/MeshData.h"

using namespace rtgi;

int main(int argc, char** argv) try {
    if (argc != 2) return std::fprintf(stderr, "usage: rtgi-minimal OUT.png\n"), 2;
    const std::uint32_t w = 320, h = 240;
    registerBuiltinBackends();
    render::BackendInstance gl = render::createBackend("gl", {.context = "egl", .width = w, .height = h});
    render::CRenderDevice& dev = *gl.device;

    CResourceManager resources;   // RTGI_DATA_DIR: the installed package's data, from rtgi::rtgi
    resources.addFolder(ResourceKind::Shader, RTGI_DATA_DIR "/shaders");
    CDefaultSceneManager scene(dev);
    scene.root().addChild("floor").addEntity({.mesh = CMesh::create(dev, makePlane(8, 8, 1), "floor")});
    CSceneNode& box = scene.root().addChild("box");
    box.setTranslation({0, 0.5f, 0});
    box.addEntity({.mesh = CMesh::create(dev, makeBox({1, 1, 1}), "box")});
    scene.lights().push_back({.name = "lamp", .position = {2, 5, 3}});
    CCamera camera;
    camera.setPerspective(glm::radians(50.0f), 0.1f, 50.0f);
    camera.lookAt({0, 1.6f, 3}, {0, 0.4f, 0});

    render::TextureHandle frame = dev.createTexture({.width = w, .height = h, .format = render::Format::RGBA8,
        .bind = render::Bind::RenderTarget | render::Bind::ShaderResource});
    render::RenderTargetViewHandle rtv = dev.createRenderTargetView({.texture = frame});
    {
        ao::CAORenderer renderer(dev, resources);
        renderer.setSettings({.method = ao::AOMethod::SSAO, .samples = 32, .radius = 0.8f, .blur = true, .aoOnAllLight = true});
        scene.update(0.0);
        renderer.render(dev.context(), scene, camera, {0, 0, w, h, &camera}, {frame, rtv}, 0.0);
    }
    std::vector<std::byte> rgba;
    if (!dev.context().readPixels(frame, rgba, render::ReadFormat::RGBA8))
        return std::fprintf(stderr, "rtgi-minimal: readback failed\n"), 1;
    writeImage(argv[1], int(w), int(h), 4, flipRowsAs<std::uint8_t>(rgba, int(w), int(h), 4).data());
    dev.destroyRenderTargetView(rtv);
    dev.destroyTexture(frame);
    return 0;
} catch (const std::exception& e) {
    std::fprintf(stderr, "rtgi-minimal: %s\n", e.what());
    return 1;
}
