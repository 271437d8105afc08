#pragma once
// A device of each registered backend, for tests that every backend must pass.
// GL runs on EGL (Mesa surfaceless in CI); when no EGL context can be made here the GL
// case skips with the provider's own reason. Programs come from programDesc(), in the
// language of the backend under test (BackendShaders.h).
#include <gtest/gtest.h>

#include "TestData.h"

#include <memory>
#include <string>

#include "BackendShaders.h"
#include "BuiltinBackends.h"
#include "core/Error.h"
#include "render/BackendRegistry.h"
#include "render/CRenderContext.h"

namespace rtgi::test {

class BackendTest : public ::testing::TestWithParam<std::string> {
protected:
    void SetUp() override {
        registerBuiltinBackends();
        try {
            backend_ = render::createBackend(GetParam(), {.width = 64, .height = 64});
        } catch (const Error& e) {
            RTGI_SKIP_MISSING() << "backend " << GetParam() << " unavailable here: " << e.what();
        }
    }
    render::CRenderDevice& dev() { return *backend_.device; }
    render::CRenderContext& ctx() { return backend_.device->context(); }
    render::ValidationError last() { return dev().validation().last(); }
    render::ProgramDesc programDesc(TestProgram p) { return testProgram(GetParam(), p); }

    render::BackendInstance backend_;
};

inline std::string backendName(const ::testing::TestParamInfo<std::string>& info) { return info.param; }

} // namespace rtgi::test
