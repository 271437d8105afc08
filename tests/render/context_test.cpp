// Proof that every context provider really draws: create a context, load the GL functions
// through its own loader, render a triangle into an FBO, read it back.
#include "gl/GLApi.h"
#include "gl/GLDebug.h"
#include "gl/context/GLContextProvider.h"

#include "ImageCompare.h"
#include "TestData.h"
#include "core/Error.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

namespace {

using rtgi::gl::ContextOptions;
using rtgi::gl::IGLContext;
using rtgi::test::Image;

constexpr int kSize = 64;
// Clear (0.1, 0.2, 0.3) and triangle (1, 0.5, 0.25) as 8-bit values; GL may round 127.5
// either way, so pixel checks allow 1.
constexpr int kClear[4] = {26, 51, 77, 255};
constexpr int kTriangle[4] = {255, 128, 64, 255};

double msSince(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

GLuint compile(GLenum stage, const char* src) {
    GLuint s = glCreateShader(stage);
    glShaderSource(s, 1, &src, nullptr);
    glCompileShader(s);
    GLint ok = 0;
    glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[1024] = {};
        glGetShaderInfoLog(s, sizeof log, nullptr, log);
        ADD_FAILURE() << "shader compile failed: " << log;
    }
    return s;
}

// Renders the triangle into a kSize x kSize RGBA8 FBO and returns it, rows top to bottom.
Image drawTriangle() {
    GLuint tex = 0, fbo = 0;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, kSize, kSize, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glGenFramebuffers(1, &fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, tex, 0);
    EXPECT_EQ(glCheckFramebufferStatus(GL_FRAMEBUFFER), static_cast<GLenum>(GL_FRAMEBUFFER_COMPLETE));

    const char* vs = "#version 330 core\n"
                     "layout(location = 0) in vec2 pos;\n"
                     "void main() { gl_Position = vec4(pos, 0.0, 1.0); }\n";
    const char* fs = "#version 330 core\n"
                     "out vec4 color;\n"
                     "void main() { color = vec4(1.0, 0.5, 0.25, 1.0); }\n";
    GLuint v = compile(GL_VERTEX_SHADER, vs), f = compile(GL_FRAGMENT_SHADER, fs);
    GLuint prog = glCreateProgram();
    glAttachShader(prog, v);
    glAttachShader(prog, f);
    glLinkProgram(prog);
    GLint linked = 0;
    glGetProgramiv(prog, GL_LINK_STATUS, &linked);
    EXPECT_TRUE(linked);

    const float verts[] = {-0.8f, -0.8f, 0.8f, -0.8f, 0.0f, 0.8f};
    GLuint vao = 0, vbo = 0;
    glGenVertexArrays(1, &vao);
    glBindVertexArray(vao);
    glGenBuffers(1, &vbo);
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    glBufferData(GL_ARRAY_BUFFER, sizeof verts, verts, GL_STATIC_DRAW);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, nullptr);
    glEnableVertexAttribArray(0);

    glViewport(0, 0, kSize, kSize);
    glClearColor(0.1f, 0.2f, 0.3f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glUseProgram(prog);
    glDrawArrays(GL_TRIANGLES, 0, 3);

    Image bottomUp(kSize, kSize, 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, kSize, kSize, GL_RGBA, GL_UNSIGNED_BYTE, bottomUp.pixels.data());
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));

    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glDeleteFramebuffers(1, &fbo);
    glDeleteTextures(1, &tex);
    glDeleteBuffers(1, &vbo);
    glDeleteVertexArrays(1, &vao);
    glDeleteProgram(prog);
    glDeleteShader(v);
    glDeleteShader(f);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));

    Image img(kSize, kSize, 4);
    for (int y = 0; y < kSize; ++y)
        std::copy_n(bottomUp.at(0, kSize - 1 - y), kSize * 4, img.at(0, y));
    return img;
}

void expectPixel(const Image& img, int x, int y, const int (&rgba)[4], const char* what) {
    const std::uint8_t* p = img.at(x, y);
    for (int c = 0; c < 4; ++c)
        EXPECT_NEAR(p[c], rgba[c], 1) << what << " pixel (" << x << "," << y << ") channel " << c;
}

void expectTriangle(const Image& img) {
    expectPixel(img, kSize / 2, kSize / 2, kTriangle, "centre");
    expectPixel(img, 0, 0, kClear, "top-left corner");
    expectPixel(img, kSize - 1, kSize - 1, kClear, "bottom-right corner");
    // The apex is at the top (y = 0.8 in clip space): a pixel just below it is inside,
    // the top-left corner is not -- proves the readback is not upside down.
    expectPixel(img, kSize / 2, static_cast<int>(kSize * 0.15), kTriangle, "below the apex");
    expectPixel(img, kSize / 2, kSize - static_cast<int>(kSize * 0.05), kClear, "below the base");
}

// Creates a context, loads GL, checks it and draws; prints what it measured.
Image createAndDraw(const ContextOptions& options, std::unique_ptr<IGLContext>& ctx) {
    auto t0 = std::chrono::steady_clock::now();
    ctx = rtgi::gl::createContext(options);
    const double createMs = msSince(t0);
    t0 = std::chrono::steady_clock::now();
    const int loaded = rtgi::gl::loadFunctions(*ctx);
    const double loadMs = msSince(t0);
    // KHR_debug errors into the engine log, where the test main's check fails the test.
    if (options.debug) rtgi::gl::installDebugMessages();
    const auto info = rtgi::gl::contextInfo();
    t0 = std::chrono::steady_clock::now();
    Image img = drawTriangle();
    const double drawMs = msSince(t0);
    std::cout << "[" << ctx->description() << "] " << info.version << " | " << info.renderer << " | "
              << info.vendor << " | GLSL " << info.glslVersion << " | core " << info.coreProfile
              << " debug " << info.debugContext << " | " << loaded << " functions | create "
              << createMs << " ms, load " << loadMs << " ms, draw+readback " << drawMs << " ms\n";
    EXPECT_GE(info.major * 10 + info.minor, 45);
    EXPECT_TRUE(info.coreProfile);
    EXPECT_TRUE(GLEW_VERSION_3_3);
    // The provider's loader resolves GL 1.0/1.1 entry points too (EGL through
    // EGL_KHR_get_all_proc_addresses), or the redirections would be null.
    EXPECT_NE(ctx->getProcAddress("glClear"), nullptr);
    EXPECT_NE(ctx->getProcAddress("glReadPixels"), nullptr);
    return img;
}

void saveForInspection(const Image& img, const std::string& name) {
    rtgi::test::savePng(rtgi::test::outputDir("context") / (name + ".png"), img);
}

TEST(GLContext, EglDrawsTriangle) {
    std::unique_ptr<IGLContext> ctx;
    Image img = createAndDraw({.provider = "egl", .width = kSize, .height = kSize}, ctx);
    expectTriangle(img);
    EXPECT_TRUE(rtgi::gl::contextInfo().debugContext) << "asked for a debug context";
    saveForInspection(img, "egl");
}

TEST(GLContext, EglGivesAnExactVersion) {
    // Asking for exactly 4.5, the minimum, gives at least 4.5 (Mesa returns its highest
    // compatible version); what matters is that the explicit-version attribute path works.
    std::unique_ptr<IGLContext> ctx;
    Image img = createAndDraw({.provider = "egl", .width = kSize, .height = kSize, .debug = false,
                               .majorVersion = 4, .minorVersion = 5}, ctx);
    expectTriangle(img);
}

TEST(GLContext, OsmesaDrawsTriangle) {
    std::unique_ptr<IGLContext> ctx;
    Image img = createAndDraw({.provider = "osmesa", .width = kSize, .height = kSize}, ctx);
    expectTriangle(img);
    saveForInspection(img, "osmesa");
}

TEST(GLContext, GlfwDrawsTriangle) {
    const char* display = std::getenv("DISPLAY");
    if (!display || !*display) RTGI_SKIP_MISSING() << "DISPLAY is unset: no X server to open a window on (run under xvfb-run -a)";
    std::unique_ptr<IGLContext> ctx;
    Image img = createAndDraw({.provider = "glfw", .width = kSize, .height = kSize, .title = "rtgi context test",
                               .visible = false}, ctx);
    expectTriangle(img);
    EXPECT_GT(ctx->width(), 0);
    EXPECT_GT(ctx->height(), 0);
    EXPECT_FALSE(ctx->shouldClose());
    EXPECT_NE(ctx->window(), nullptr);
    ctx->swapBuffers();
    saveForInspection(img, "glfw");
}

// Takes the display away for one test (GLFW reads DISPLAY when it initialises) and gives it back.
class NoDisplay {
public:
    NoDisplay() {
        for (const char* name : {"DISPLAY", "WAYLAND_DISPLAY"})
            if (const char* v = std::getenv(name)) saved_.emplace_back(name, v);
        ::unsetenv("DISPLAY");
        ::unsetenv("WAYLAND_DISPLAY");
    }
    ~NoDisplay() {
        for (const auto& [name, value] : saved_) ::setenv(name.c_str(), value.c_str(), 1);
    }
    NoDisplay(const NoDisplay&) = delete;
    NoDisplay& operator=(const NoDisplay&) = delete;

private:
    std::vector<std::pair<std::string, std::string>> saved_;
};

TEST(GLContext, GlfwWithoutDisplayFailsClearly) {
    NoDisplay noDisplay;
    try {
        auto ctx = rtgi::gl::createContext({.provider = "glfw"});
        FAIL() << "a window opened without a display";
    } catch (const rtgi::Error& e) {
        const std::string msg = e.what();
        EXPECT_NE(msg.find("glfw"), std::string::npos) << msg;
        EXPECT_NE(msg.find("no display"), std::string::npos) << msg;
        EXPECT_NE(msg.find("xvfb-run"), std::string::npos) << msg;
    }
}

// EGL and OSMesa in one process. Both are Mesa and share libglapi's current dispatch,
// which glvnd does not know about: EglContext::makeCurrent therefore releases and rebinds
// even when glvnd thinks its context is current (without that, returning to EGL after
// OSMesa drew through a dead table: glGetString gave ""). Each switch of provider calls
// loadFunctions again, as GLApi.h asks.
TEST(GLContext, EglAndOsmesaInOneProcess) {
    std::unique_ptr<IGLContext> egl, osmesa;
    Image a = createAndDraw({.provider = "egl", .width = kSize, .height = kSize}, egl);
    expectTriangle(a);
    Image b = createAndDraw({.provider = "osmesa", .width = kSize, .height = kSize}, osmesa);
    expectTriangle(b);
    auto same = rtgi::test::compareImages(a, b, {.maxChannelDiff = 1, .maxFailingFraction = 0.0});
    EXPECT_TRUE(same.pass) << "EGL against OSMesa: " << same.message;

    // contextInfo().debugContext tells the two apart: EGL asked for a debug context,
    // OSMesa has none.
    egl->makeCurrent();
    rtgi::gl::loadFunctions(*egl);
    EXPECT_TRUE(rtgi::gl::contextInfo().debugContext) << "still the OSMesa context";
    expectTriangle(drawTriangle());
    osmesa->makeCurrent();
    rtgi::gl::loadFunctions(*osmesa);
    EXPECT_FALSE(rtgi::gl::contextInfo().debugContext) << "still the EGL context";
    expectTriangle(drawTriangle());
    osmesa.reset();
    egl->makeCurrent();
    rtgi::gl::loadFunctions(*egl);
    expectTriangle(drawTriangle());
}

// The other order, and destroying the context that is not current.
TEST(GLContext, OsmesaThenEglInOneProcess) {
    std::unique_ptr<IGLContext> egl, osmesa;
    expectTriangle(createAndDraw({.provider = "osmesa", .width = kSize, .height = kSize}, osmesa));
    expectTriangle(createAndDraw({.provider = "egl", .width = kSize, .height = kSize}, egl));
    osmesa->makeCurrent();
    rtgi::gl::loadFunctions(*osmesa);
    EXPECT_FALSE(rtgi::gl::contextInfo().debugContext) << "still the EGL (debug) context";
    expectTriangle(drawTriangle());
    egl.reset();
    expectTriangle(drawTriangle());
}

TEST(GLContext, TwoEglContextsShareTheDisplay) {
    // The second context must survive the first one's destruction (eglTerminate counts).
    std::unique_ptr<IGLContext> first, second;
    expectTriangle(createAndDraw({.provider = "egl", .width = kSize, .height = kSize}, first));
    expectTriangle(createAndDraw({.provider = "egl", .width = kSize, .height = kSize}, second));
    first.reset();                 // not current: must leave `second` current and working
    expectTriangle(drawTriangle());
    second->makeCurrent();
    rtgi::gl::loadFunctions(*second);
    expectTriangle(drawTriangle());
}

TEST(GLContext, UnknownProviderNamesTheChoices) {
    try {
        rtgi::gl::createContext({.provider = "vulkan"});
        FAIL() << "no error";
    } catch (const rtgi::Error& e) {
        const std::string msg = e.what();
        EXPECT_NE(msg.find("vulkan"), std::string::npos) << msg;
        EXPECT_NE(msg.find("egl, osmesa, glfw"), std::string::npos) << msg;
    }
    EXPECT_EQ(rtgi::gl::availableProviders(), (std::vector<std::string>{"egl", "osmesa", "glfw"}));
}

TEST(GLContext, TooOldVersionIsRefused) {
    EXPECT_THROW(rtgi::gl::createContext({.provider = "egl", .majorVersion = 2, .minorVersion = 1}), rtgi::Error);
    // GLSL 4.50 shaders need a 4.5 context: 3.3 is refused before any context is made.
    EXPECT_THROW(rtgi::gl::createContext({.provider = "egl", .majorVersion = 3, .minorVersion = 3}), rtgi::Error);
}

// A loader that knows nothing: loadFunctions must throw, naming the provider, not crash.
class EmptyContext final : public IGLContext {
public:
    const char* providerName() const override { return "empty"; }
    void makeCurrent() override {}
    rtgi::gl::GLProc getProcAddress(const char*) const override { return nullptr; }
    void swapBuffers() override {}
    int width() const override { return 1; }
    int height() const override { return 1; }
};

TEST(GLFunctions, EmptyLoaderThrows) {
    EmptyContext empty;
    try {
        rtgi::gl::loadFunctions(empty);
        FAIL() << "no error";
    } catch (const rtgi::Error& e) {
        EXPECT_NE(std::string(e.what()).find("empty"), std::string::npos) << e.what();
    }
}

TEST(GLFunctions, TableCoversGL11AndCore) {
    std::size_t required = 0;
    bool clear = false, drawInstanced = false, createShader = false;
    for (std::size_t i = 0; i < rtgi::gl::detail::kFunctionCount; ++i) {
        const auto& s = rtgi::gl::detail::kFunctions[i];
        required += s.required;
        const std::string n = s.name;
        clear |= n == "glClear" && s.required;
        drawInstanced |= n == "glDrawElementsInstanced" && s.required;
        createShader |= n == "glCreateShader" && s.required;
    }
    EXPECT_TRUE(clear);
    EXPECT_TRUE(drawInstanced);
    EXPECT_TRUE(createShader);
    EXPECT_GT(rtgi::gl::detail::kFunctionCount, 2000u);
    EXPECT_GT(required, 300u);
}

} // namespace
