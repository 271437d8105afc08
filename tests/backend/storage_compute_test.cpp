// Storage buffers and compute: the validation every backend gives (Conformance, on each
// registered backend) and what a real device makes of them (on GL and Vulkan): a dispatch's writes read
// back, seen by the next draw, and a draw's own storage writes counted.
#include <algorithm>
#include <array>
#include <cstring>

#include "BackendFixture.h"
#include "LoggedErrorCheck.h"
#include "null/NullDriver.h"

namespace rtgi::test {
namespace {
using namespace render;

std::vector<std::uint32_t> asUints(const std::vector<std::byte>& bytes) {
    std::vector<std::uint32_t> v(bytes.size() / 4);
    std::memcpy(v.data(), bytes.data(), v.size() * 4);
    return v;
}

std::vector<std::uint32_t> counting(std::uint32_t n) {
    std::vector<std::uint32_t> v(n);
    for (std::uint32_t i = 0; i < n; ++i) v[i] = i;
    return v;
}

using StorageConformance = BackendTest;

TEST_P(StorageConformance, BufferBytesRoundTripThroughUpdatesAndReadback) {
    const auto values = counting(64);
    auto b = dev().createBuffer({.size = 256, .bind = Bind::Storage, .initialData = values.data(), .label = "values"});
    ASSERT_TRUE(b);
    std::vector<std::byte> out;
    ASSERT_TRUE(ctx().readBuffer(b, out));
    EXPECT_EQ(asUints(out), values);
    const std::uint32_t patch[2] = {1000, 1001};
    ctx().updateBuffer(b, patch, sizeof patch, 40);
    ASSERT_TRUE(ctx().readBuffer(b, out, 36, 16));
    EXPECT_EQ(asUints(out), (std::vector<std::uint32_t>{9, 1000, 1001, 12}));
    dev().destroyBuffer(b);
}

TEST_P(StorageConformance, ReadbackStaysInsideTheBufferAndOutsidePasses) {
    ExpectLoggedErrors expected{"RTGI-V-BUFFER-RANGE", "RTGI-V-TRANSFER-IN-PASS"};
    auto b = dev().createBuffer({.size = 64, .bind = Bind::Storage});
    std::vector<std::byte> out;
    EXPECT_FALSE(ctx().readBuffer(b, out, 60, 8));
    EXPECT_EQ(last(), ValidationError::BufferRange);
    EXPECT_FALSE(ctx().readBuffer(b, out, 64));
    EXPECT_EQ(last(), ValidationError::BufferRange);
    EXPECT_TRUE(ctx().readBuffer(b, out, 60, 4));
    EXPECT_EQ(out.size(), 4u);
    auto t = dev().createTexture({.width = 4, .height = 4, .bind = Bind::RenderTarget});
    auto rtv = dev().createRenderTargetView({.texture = t});
    ctx().beginRenderPass({.colors = {{.view = rtv}}});
    EXPECT_FALSE(ctx().readBuffer(b, out));
    EXPECT_EQ(last(), ValidationError::TransferInPass);
    ctx().endRenderPass();
    dev().destroyRenderTargetView(rtv);
    dev().destroyTexture(t);
    dev().destroyBuffer(b);
}

TEST_P(StorageConformance, ProgramsAreGraphicsOrComputeNeverBoth) {
    ExpectLoggedErrors expected{"RTGI-V-PROGRAM-STAGES-MIXED", "RTGI-V-PIPELINE-PROGRAM-KIND",
                                "RTGI-V-PIPELINE-PROGRAM-MISSING"};
    ProgramDesc mixed = programDesc(TestProgram::SolidColor);
    mixed.computeSource = programDesc(TestProgram::DoubleEachValue).computeSource;
    EXPECT_FALSE(dev().createProgram(mixed));
    EXPECT_EQ(last(), ValidationError::ProgramStagesMixed);

    auto compute = dev().createProgram(programDesc(TestProgram::DoubleEachValue));
    auto graphics = dev().createProgram(programDesc(TestProgram::SolidColor));
    ASSERT_TRUE(compute);
    ASSERT_TRUE(graphics);
    EXPECT_FALSE(dev().createPipeline({.program = compute}));
    EXPECT_EQ(last(), ValidationError::PipelineProgramKind);
    EXPECT_FALSE(dev().createComputePipeline({.program = graphics}));
    EXPECT_EQ(last(), ValidationError::PipelineProgramKind);
    EXPECT_FALSE(dev().createComputePipeline({}));
    EXPECT_EQ(last(), ValidationError::PipelineProgramMissing);

    auto pipeline = dev().createComputePipeline({.program = compute, .label = "double"});
    ASSERT_TRUE(pipeline);
    EXPECT_EQ(dev().stats().computePipelines, 1u);
    EXPECT_EQ(dev().stats().pipelines, 0u);
    dev().destroyComputePipeline(pipeline);
    EXPECT_EQ(dev().stats().computePipelines, 0u);
    dev().destroyProgram(compute);
    dev().destroyProgram(graphics);
}

TEST_P(StorageConformance, DispatchNeedsAPipelineOutsidePassesAndGroupsInRange) {
    ExpectLoggedErrors expected{"RTGI-V-DISPATCH-NO-PIPELINE", "RTGI-V-DISPATCH-IN-PASS", "RTGI-V-DISPATCH-TOO-LARGE",
                                "RTGI-V-HANDLE-STALE"};
    ctx().dispatch(1);
    EXPECT_EQ(last(), ValidationError::DispatchNoPipeline);
    auto program = dev().createProgram(programDesc(TestProgram::DoubleEachValue));
    auto pipeline = dev().createComputePipeline({.program = program});
    auto values = dev().createBuffer({.size = 256, .bind = Bind::Storage});
    ctx().setComputePipeline(pipeline);
    ctx().setStorageBuffer(kValuesSlot, values);

    auto t = dev().createTexture({.width = 4, .height = 4, .bind = Bind::RenderTarget});
    auto rtv = dev().createRenderTargetView({.texture = t});
    ctx().beginRenderPass({.colors = {{.view = rtv}}});
    ctx().dispatch(1);
    EXPECT_EQ(last(), ValidationError::DispatchInPass);
    ctx().endRenderPass();

    const auto& groups = dev().info().limits.maxComputeWorkGroups;
    dev().validation().clear();
    ctx().dispatch(groups[0], groups[1], groups[2]);   // the most a dispatch may launch is allowed...
    EXPECT_EQ(dev().validation().count(), 0u);
    ctx().dispatch(1, groups[1] + 1);                 // ...one more is not
    EXPECT_EQ(last(), ValidationError::DispatchTooLarge);
    dev().validation().clear();
    ctx().dispatch(0);                                 // a warning and a no-op
    EXPECT_EQ(last(), ValidationError::DispatchZeroCount);

    dev().destroyComputePipeline(pipeline);
    ctx().dispatch(1);
    EXPECT_EQ(last(), ValidationError::HandleStale);
    dev().destroyRenderTargetView(rtv);
    dev().destroyTexture(t);
    dev().destroyBuffer(values);
    dev().destroyProgram(program);
}

TEST_P(StorageConformance, StorageBindingsAreChecked) {
    ExpectLoggedErrors expected{"RTGI-V-SLOT-RANGE", "RTGI-V-BUFFER-BIND-MISSING", "RTGI-V-BUFFER-RANGE",
                                "RTGI-V-STORAGE-ALIGNMENT", "RTGI-V-HANDLE-STALE"};
    auto program = dev().createProgram(programDesc(TestProgram::DoubleEachValue));
    auto pipeline = dev().createComputePipeline({.program = program});
    ctx().setComputePipeline(pipeline);
    const std::uint32_t alignment = dev().info().limits.storageBufferOffsetAlignment;
    auto values = dev().createBuffer({.size = 4 * alignment, .bind = Bind::Storage});
    auto vertices = dev().createBuffer({.size = 256, .bind = Bind::Vertex});

    ctx().setStorageBuffer(kMaxStorageSlots, values);
    EXPECT_EQ(last(), ValidationError::SlotRange);

    ctx().setStorageBuffer(kValuesSlot, vertices);
    ctx().dispatch(1);
    EXPECT_EQ(last(), ValidationError::BufferBindMissing);

    ctx().setStorageBuffer(kValuesSlot, values, alignment, 3 * alignment + 4);
    ctx().dispatch(1);
    EXPECT_EQ(last(), ValidationError::BufferRange);
    ctx().setStorageBuffer(kValuesSlot, values, 4 * alignment);   // nothing left past the end
    ctx().dispatch(1);
    EXPECT_EQ(last(), ValidationError::BufferRange);

    if (alignment > 1) {
        ctx().setStorageBuffer(kValuesSlot, values, alignment / 2, alignment);
        ctx().dispatch(1);
        EXPECT_EQ(last(), ValidationError::StorageAlignment);
    }
    dev().validation().clear();
    ctx().setStorageBuffer(kValuesSlot, values, alignment, alignment);
    ctx().dispatch(1);
    EXPECT_EQ(dev().validation().count(), 0u);

    dev().destroyBuffer(values);   // still bound: the next dispatch finds it gone
    ctx().dispatch(1);
    EXPECT_EQ(last(), ValidationError::HandleStale);
    ctx().setStorageBuffer(kValuesSlot, {});   // an empty slot is no error
    dev().validation().clear();
    ctx().dispatch(1);
    EXPECT_EQ(dev().validation().count(), 0u);
    dev().destroyBuffer(vertices);
    dev().destroyComputePipeline(pipeline);
    dev().destroyProgram(program);
}

INSTANTIATE_TEST_SUITE_P(EveryBackend, StorageConformance,
                         ::testing::ValuesIn(std::vector<std::string>(kBuiltinBackendNames.begin(),
                                                                      kBuiltinBackendNames.end())),
                         backendName);

// A binding larger than the device binds at once: the null backend reports a small limit so
// the check is reached without allocating a buffer of the real one (128 MiB on llvmpipe).
TEST(StorageLimits, ABindingLargerThanTheDeviceAllowsIsRefused) {
    ExpectLoggedErrors expected{"RTGI-V-STORAGE-RANGE-TOO-LARGE"};
    CRenderDevice dev(std::make_unique<null::NullDriver>(8, 8, DeviceLimits{.maxStorageBufferRange = 1024,
                                                                              .storageBufferOffsetAlignment = 16}));
    auto program = dev.createProgram({.computeSource = "null", .computeName = "any.comp"});
    auto pipeline = dev.createComputePipeline({.program = program});
    auto big = dev.createBuffer({.size = 2048, .bind = Bind::Storage});
    auto& ctx = dev.context();
    ctx.setComputePipeline(pipeline);
    ctx.setStorageBuffer(0, big, 0, 1024);
    ctx.dispatch(1);
    EXPECT_EQ(dev.validation().count(), 0u);
    ctx.setStorageBuffer(0, big, 1024);   // size 0: the 1024 bytes left
    ctx.dispatch(1);
    EXPECT_EQ(dev.validation().count(), 0u);
    ctx.setStorageBuffer(0, big, 0, 1040);
    ctx.dispatch(1);
    EXPECT_EQ(dev.validation().last(), ValidationError::StorageRangeTooLarge);
    ctx.setStorageBuffer(0, big);   // size 0: the whole buffer, 2048 bytes
    dev.validation().clear();
    ctx.dispatch(1);
    EXPECT_EQ(dev.validation().last(), ValidationError::StorageRangeTooLarge);
}

// ---- on a real GPU -------------------------------------------------------------------

class ComputeOnDevice : public BackendTest {
protected:
    // A pipeline of a program that covers the target: no culling, no depth test.
    PipelineHandle coverPipeline(TestProgram program) {
        PipelineDesc desc{.program = dev().createProgram(programDesc(program))};
        desc.raster.cull = CullMode::None;
        desc.depth.test = Toggle::Off;
        return dev().createPipeline(desc);
    }
};

TEST_P(ComputeOnDevice, ADispatchWritesWhatReadbackSees) {
    auto program = dev().createProgram(programDesc(TestProgram::DoubleEachValue));
    auto pipeline = dev().createComputePipeline({.program = program});
    ASSERT_TRUE(pipeline);
    const auto values = counting(1000);   // 16 groups of 64, the last one partly outside the array
    auto b = dev().createBuffer({.size = values.size() * 4, .bind = Bind::Storage, .initialData = values.data()});
    ctx().setComputePipeline(pipeline);
    ctx().setStorageBuffer(kValuesSlot, b);
    ctx().dispatch(16);
    ctx().dispatch(16);   // the second sees the first's writes
    std::vector<std::byte> out;
    ASSERT_TRUE(ctx().readBuffer(b, out));
    const auto result = asUints(out);
    ASSERT_EQ(result.size(), values.size());
    for (std::uint32_t i = 0; i < result.size(); ++i) ASSERT_EQ(result[i], 4 * i + 3) << "value " << i;
    EXPECT_EQ(dev().validation().count(), 0u);
}

TEST_P(ComputeOnDevice, ABindingAtAnOffsetSeesOnlyItsRange) {
    auto program = dev().createProgram(programDesc(TestProgram::DoubleEachValue));
    auto pipeline = dev().createComputePipeline({.program = program});
    // Thirds of at least 256 bytes each, a multiple of the (power-of-two) offset alignment.
    const std::uint32_t alignment = std::max(dev().info().limits.storageBufferOffsetAlignment, 256u);
    const std::uint32_t n = 3 * alignment / 4;   // uints in three thirds
    const auto values = counting(n);
    auto b = dev().createBuffer({.size = n * 4, .bind = Bind::Storage, .initialData = values.data()});
    ctx().setComputePipeline(pipeline);
    ctx().setStorageBuffer(kValuesSlot, b, alignment, alignment);   // the middle third
    ctx().dispatch((n + 63) / 64);
    ctx().setStorageBuffer(kValuesSlot, b, 2 * alignment);           // then the last third: rebound
    ctx().dispatch((n + 63) / 64);
    std::vector<std::byte> out;
    ASSERT_TRUE(ctx().readBuffer(b, out));
    const auto result = asUints(out);
    const std::uint32_t third = alignment / 4;
    for (std::uint32_t i = 0; i < n; ++i) {
        const std::uint32_t expected = i < third ? i : 2 * i + 1;
        ASSERT_EQ(result[i], expected) << "value " << i << " (a third is " << third << " values)";
    }
}

TEST_P(ComputeOnDevice, ADrawSeesWhatTheDispatchBeforeItWrote) {
    auto store = dev().createProgram(programDesc(TestProgram::StoreColor));
    auto storePipeline = dev().createComputePipeline({.program = store});
    auto showPipeline = coverPipeline(TestProgram::ColorFromStorage);
    ASSERT_TRUE(storePipeline);
    ASSERT_TRUE(showPipeline);
    auto colors = dev().createBuffer({.size = 16, .bind = Bind::Storage});
    auto params = dev().createBuffer({.size = 16, .usage = BufferUsage::Dynamic, .bind = Bind::Uniform});
    auto target = dev().createTexture({.width = 8, .height = 8, .bind = Bind::RenderTarget});
    auto rtv = dev().createRenderTargetView({.texture = target});
    ctx().setStorageBuffer(kColorsSlot, colors);
    ctx().setUniformBuffer(kSolidColorBlock, params);

    // Twice with different colours, so neither frame can pass on what an earlier one left.
    for (const auto& c : {std::array<float, 4>{1, 0, 0, 1}, std::array<float, 4>{0, 0.5f, 1, 1}}) {
        ctx().updateBuffer(params, c.data(), 16);
        ctx().setComputePipeline(storePipeline);
        ctx().dispatch(1);
        ctx().beginRenderPass({.colors = {{.view = rtv, .load = LoadAction::Clear}}});
        ctx().setPipeline(showPipeline);
        ctx().draw(3);
        ctx().endRenderPass();
        std::vector<std::byte> px;
        ASSERT_TRUE(ctx().readPixels(target, px, ReadFormat::RGBA8, {3, 5, 1, 1}));
        EXPECT_NEAR(int(px[0]), int(c[0] * 255), 1);
        EXPECT_NEAR(int(px[1]), int(c[1] * 255), 1);
        EXPECT_NEAR(int(px[2]), int(c[2] * 255), 1);
    }
    EXPECT_EQ(dev().validation().count(), 0u);
}

TEST_P(ComputeOnDevice, FragmentsWriteStorageThatReadbackCounts) {
    auto pipeline = coverPipeline(TestProgram::CountFragments);
    ASSERT_TRUE(pipeline);
    const std::uint32_t zero = 0;
    auto count = dev().createBuffer({.size = 4, .bind = Bind::Storage, .initialData = &zero});
    auto target = dev().createTexture({.width = 24, .height = 10, .bind = Bind::RenderTarget});
    auto rtv = dev().createRenderTargetView({.texture = target});
    ctx().setStorageBuffer(kValuesSlot, count);
    ctx().beginRenderPass({.colors = {{.view = rtv}}});
    ctx().setPipeline(pipeline);
    ctx().draw(3);
    ctx().endRenderPass();
    std::vector<std::byte> out;
    ASSERT_TRUE(ctx().readBuffer(count, out));
    EXPECT_EQ(asUints(out)[0], 24u * 10u);
    EXPECT_EQ(dev().validation().count(), 0u);
}

TEST_P(ComputeOnDevice, TheDeviceReportsItsStorageAndComputeLimits) {
    const DeviceLimits& l = dev().info().limits;
    // GL 4.3's minimums: 16 MiB a storage block, 65535 groups a dimension; alignment a power of two.
    EXPECT_GE(l.maxStorageBufferRange, 16u << 20);
    EXPECT_GE(l.maxComputeWorkGroups[0], 65535u);
    EXPECT_GE(l.maxComputeWorkGroups[2], 65535u);
    EXPECT_GE(l.storageBufferOffsetAlignment, 1u);
    EXPECT_EQ(l.storageBufferOffsetAlignment & (l.storageBufferOffsetAlignment - 1), 0u);
}

INSTANTIATE_TEST_SUITE_P(GL, ComputeOnDevice, ::testing::Values(std::string("gl")), backendName);
INSTANTIATE_TEST_SUITE_P(Vulkan, ComputeOnDevice, ::testing::Values(std::string("vulkan")), backendName);

} // namespace
} // namespace rtgi::test
