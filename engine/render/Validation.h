#pragma once
// The validation layer's error ids.
//
// Every call into a CRenderDevice or CRenderContext is checked before a backend sees it.
// A failed check does nothing else (the create returns an invalid handle, the draw is
// skipped), logs one error line that starts with the id, and is recorded so that tests
// can assert on the id rather than the wording:
//
//     auto view = device.createRenderTargetView({.texture = depthTexture});
//     EXPECT_FALSE(view);
//     EXPECT_EQ(device.validation().last(), ValidationError::ViewFormatMismatch);
//
// Ids are stable: append new ones, never renumber.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace rtgi::render {

enum class ValidationError : std::uint16_t {
    None = 0,
    HandleNull = 1,            // a required handle is zero
    HandleStale = 2,           // the handle's resource was destroyed (or never existed)
    PoolExhausted = 3,         // too many live resources of one kind
    BufferSizeZero = 10,
    BufferBindMissing = 11,    // bound as vertex/index/uniform without that Bind flag
    BufferRange = 12,          // update or bind past the buffer's end
    TextureSize = 20,          // width/height zero or above the device limit
    TextureFormat = 21,
    TextureMipLevels = 22,
    TextureBindMissing = 23,   // view needs a Bind flag the texture was not made with
    ViewFormatMismatch = 24,   // render-target view of a depth texture and the like
    ViewMipRange = 25,
    TextureHasViews = 26,      // destroying a texture whose views are alive
    ProgramSourceMissing = 30,
    ProgramCompile = 31,       // compile or link failed; the log names file and line
    ProgramSlotRange = 32,
    PipelineProgramMissing = 40,
    PipelineLayout = 41,       // attribute without buffer stride, bad format, overlap
    DrawNoPipeline = 50,
    DrawNoTarget = 51,         // no render target and no depth target bound
    DrawVertexBufferMissing = 52,
    DrawIndexBufferMissing = 53,
    DrawRange = 54,            // vertices or indices read past a buffer's end
    DrawZeroCount = 55,        // only a warning-level record; the draw is a no-op
    TargetSizeMismatch = 60,   // bound targets differ in size
    TargetTooMany = 61,
    TargetSameTwice = 62,
    SlotRange = 70,            // texture/uniform/vertex-buffer slot out of range
    ViewportInvalid = 71,
    ReadbackRange = 80,        // readback rectangle outside the texture
    ReadbackFormat = 81,       // depth read as colour, or the reverse
    CopyMismatch = 82,         // copy between textures of different size or format
    TimerState = 90,           // end without begin, nested begins, result of unused query
    BackendFailure = 100,      // the backend reported an error (a GL error, out of memory)
    PassRequired = 101,        // a draw or setViewport outside beginRenderPass/endRenderPass
    PassNesting = 102,         // a pass begun inside a pass, ended outside one, or a transfer
                               // (copy, readback, blit, mip generation) inside one
    PassSwapChainMixed = 103,  // a swap-chain pass with a second colour or a depth attachment
    FrameState = 104,          // the swap chain used outside beginFrame/present, or frames nested
};

std::string_view id(ValidationError e);   // "RTGI-V-HANDLE-STALE"

class CValidation {
public:
    // Records and logs a failure; returns false so checks read `return fail(...)`.
    bool fail(ValidationError e, std::string_view detail);
    ValidationError last() const { return errors_.empty() ? ValidationError::None : errors_.back(); }
    std::size_t count() const { return errors_.size(); }
    std::size_t count(ValidationError e) const;
    const std::vector<ValidationError>& errors() const { return errors_; }
    void clear() { errors_.clear(); }

private:
    std::vector<ValidationError> errors_;
};

} // namespace rtgi::render
