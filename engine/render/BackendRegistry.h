#pragma once
// The table of rendering backends.
//
// A backend registers a factory under a name ("gl", "null"); applications and tests pick
// one by name and get a device plus the surface it presents to:
//
//     rtgi::registerBuiltinBackends();                 // backends/BuiltinBackends.h
//     auto backend = rtgi::render::createBackend("gl", {.width = 512, .height = 512});
//     CRenderDevice& device = *backend.device;
//
// What only one backend understands travels in BackendOptions::specific, as that backend's
// own options struct (the GL backend's context provider: gl::GLOptions, gl/GLBackend.h):
//
//     createBackend("gl", {.width = 512, .height = 512, .specific = gl::GLOptions{.context = "osmesa"}});
//
// The engine never includes a backend: backends add themselves to this table.
#include <any>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "render/CRenderDevice.h"

namespace rtgi { class CInputManager; }

namespace rtgi::render {

struct BackendOptions {
    std::uint32_t width = 0;       // 0 means 640
    std::uint32_t height = 0;      // 0 means 480
    bool window = false;           // show frames in a window (needs a display); else headless
    std::string title;             // window title, when windowed
    bool visible = true;
    bool vsync = false;
    bool debug = true;             // the API's own debug messages into the log
    // One backend's own options struct, or empty for its defaults. A backend given a type
    // it does not know throws rtgi::Error naming it.
    std::any specific;
};

// Where frames are shown: a window, or nothing (headless). Headless surfaces still
// report a size so applications can size their targets the same way. Frames reach it
// through the device's swap chain (CRenderContext::beginFrame/present).
class IPresentationSurface {
public:
    virtual ~IPresentationSurface() = default;
    virtual std::uint32_t width() const = 0;
    virtual std::uint32_t height() const = 0;
    virtual bool windowed() const = 0;
    virtual void pollEvents() {}
    virtual bool shouldClose() const { return false; }
    virtual void setTitle(const std::string&) {}
    // Routes the window's keyboard and mouse into `input` (no-op when headless).
    virtual void attachInput(CInputManager&) {}
    virtual std::string name() const = 0;   // "egl", "osmesa", "glfw", "null"
};

struct BackendInstance {
    std::unique_ptr<IPresentationSurface> surface;   // declared first: outlives the device
    std::unique_ptr<CRenderDevice> device;
};

struct BackendEntry {
    std::string name;
    std::string description;
    std::function<BackendInstance(const BackendOptions&)> create;   // throws rtgi::Error
};

void registerBackend(BackendEntry entry);              // replaces an entry of the same name
const std::vector<BackendEntry>& registeredBackends();
// Throws rtgi::Error naming the backend and listing the registered ones when unknown.
BackendInstance createBackend(const std::string& name, const BackendOptions& options);

} // namespace rtgi::render
