// The validation table and the validate*Desc functions on their own, without a device:
// one id per meaning, and each check refusing what it is there to refuse.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "LoggedErrorCheck.h"
#include "render/ValidateDesc.h"

namespace rtgi::test {
namespace {
using namespace render;

TEST(ValidationTable, IdsAreDistinctAndDescribed) {
    std::set<std::string> ids;
    std::set<int> numbers;
    for (ValidationError e : allValidationErrors()) {
        const std::string s(id(e));
        EXPECT_EQ(s.rfind("RTGI-V-", 0), 0u) << s;
        EXPECT_TRUE(ids.insert(s).second) << s << " appears twice";
        EXPECT_TRUE(numbers.insert(int(e)).second) << s << " shares its number";
        EXPECT_FALSE(meaning(e).empty()) << s;
    }
    EXPECT_EQ(id(ValidationError::DrawFeedbackLoop), "RTGI-V-DRAW-FEEDBACK-LOOP");
    EXPECT_EQ(id(ValidationError(9999)), "RTGI-V-UNKNOWN");
}

TEST(ValidationTable, SeverityComesFromTheTable) {
    EXPECT_EQ(severity(ValidationError::DrawZeroCount), ValidationSeverity::Warning);
    EXPECT_EQ(severity(ValidationError::HandleStale), ValidationSeverity::Error);
}

TEST(ValidateDesc, AcceptsWhatTheEngineMakes) {
    CValidation v;
    EXPECT_TRUE(validateBufferDesc({.size = 64, .bind = Bind::Uniform}, v));
    EXPECT_TRUE(validateTextureDesc({.width = 256, .height = 128, .mipLevels = kFullMipChain, .format = Format::RGBA16F,
                                     .bind = Bind::RenderTarget | Bind::ShaderResource}, DeviceLimits{}, v));
    EXPECT_TRUE(validateSamplerDesc({.minFilter = Filter::Nearest, .addressU = AddressMode::ClampToBorder}, v));
    EXPECT_TRUE(validateProgramDesc({.vertexSource = "v", .fragmentSource = "f"}, v));
    EXPECT_TRUE(validatePipelineDesc({.program = ProgramHandle::make(1, 1), .topology = Topology::Points}, v));
    EXPECT_TRUE(validateViewport({.minDepth = 0.25f, .maxDepth = 0.5f}, v));
    EXPECT_EQ(v.count(), 0u);
}

TEST(ValidateDesc, EnumValuesOutsideTheirEnumAreRefused) {
    ExpectLoggedErrors expected{"RTGI-V-BUFFER-USAGE", "RTGI-V-TEXTURE-FORMAT", "RTGI-V-SAMPLER-FILTER",
                                "RTGI-V-SAMPLER-ADDRESS", "RTGI-V-PIPELINE-STATE", "RTGI-V-PIPELINE-LAYOUT"};
    CValidation v;
    EXPECT_FALSE(validateBufferDesc({.size = 4, .usage = BufferUsage(7)}, v));
    EXPECT_EQ(v.last(), ValidationError::BufferUsage);
    EXPECT_FALSE(validateTextureDesc({.width = 4, .height = 4, .format = Format(200)}, DeviceLimits{}, v));
    EXPECT_EQ(v.last(), ValidationError::TextureFormat);
    EXPECT_FALSE(validateSamplerDesc({.mipFilter = MipFilter(3)}, v));
    EXPECT_EQ(v.last(), ValidationError::SamplerFilter);
    EXPECT_FALSE(validateSamplerDesc({.addressV = AddressMode(4)}, v));
    EXPECT_EQ(v.last(), ValidationError::SamplerAddress);
    PipelineDesc p{.program = ProgramHandle::make(1, 1)};
    p.blend.dst = BlendFactor(6);
    EXPECT_FALSE(validatePipelineDesc(p, v));
    EXPECT_EQ(v.last(), ValidationError::PipelineState);
    p = {.program = ProgramHandle::make(1, 1)};
    p.layout.attributes[0] = {VertexFormat::Count, 0, 0, 0};
    p.layout.buffers[0] = {16, false};
    EXPECT_FALSE(validatePipelineDesc(p, v));
    EXPECT_EQ(v.last(), ValidationError::PipelineLayout);
    EXPECT_EQ(v.count(), 6u);
}

TEST(ValidateDesc, ViewsNeedFlagsFormatAndMips) {
    ExpectLoggedErrors expected{"RTGI-V-VIEW-MIP-RANGE", "RTGI-V-TEXTURE-BIND-MISSING", "RTGI-V-VIEW-FORMAT-MISMATCH"};
    CValidation v;
    const TextureRecord color = describeTexture({.width = 8, .height = 8, .mipLevels = 2, .bind = Bind::ShaderResource});
    EXPECT_EQ(color.mipLevels, 2u);
    EXPECT_TRUE(validateViewDesc(ViewKind::ShaderResource, color, "t", 1, 0, v));
    EXPECT_FALSE(validateViewDesc(ViewKind::ShaderResource, color, "t", 1, 2, v));
    EXPECT_EQ(v.last(), ValidationError::ViewMipRange);
    EXPECT_FALSE(validateViewDesc(ViewKind::RenderTarget, color, "t", 0, 1, v));
    EXPECT_EQ(v.last(), ValidationError::TextureBindMissing);
    EXPECT_FALSE(validateViewDesc(ViewKind::DepthStencil, color, "t", 0, 1, v));
    EXPECT_EQ(v.last(), ValidationError::ViewFormatMismatch);
}

TEST(ValidateDesc, ViewportDepthRange) {
    ExpectLoggedErrors expected{"RTGI-V-VIEWPORT-INVALID"};
    CValidation v;
    EXPECT_FALSE(validateViewport({.minDepth = 0.75f, .maxDepth = 0.25f}, v));
    EXPECT_EQ(v.last(), ValidationError::ViewportInvalid);
}

} // namespace
} // namespace rtgi::test
