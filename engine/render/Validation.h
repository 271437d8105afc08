#pragma once
// The validation layer's error ids, each with its one meaning beside it.
//
// Every call into a CRenderDevice or CRenderContext is checked before a backend sees it.
// A failed check does nothing else (the create returns an invalid handle, the draw is
// skipped), logs one line that starts with the id, and is recorded so that tests can
// assert on the id rather than the wording:
//
//     auto view = device.createRenderTargetView({.texture = depthTexture});
//     EXPECT_FALSE(view);
//     EXPECT_EQ(device.validation().last(), ValidationError::ViewFormatMismatch);
//
// The table below is the only list of ids: the enum, the "RTGI-V-..." strings, the
// severities and the messages are all made from it. An id names one kind of mistake;
// a new kind of check gets a new row rather than borrowing a near one. Numbers are
// stable: append rows, never renumber.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace rtgi::render {

// X(Name, number, "ID-SUFFIX", severity, "what it means")
#define RTGI_VALIDATION_ERRORS(X)                                                                          \
    X(None, 0, "NONE", Error, "no error")                                                                  \
    X(HandleNull, 1, "HANDLE-NULL", Error, "a required handle is zero")                                    \
    X(HandleStale, 2, "HANDLE-STALE", Error, "the handle's resource was destroyed or never existed")       \
    X(PoolExhausted, 3, "POOL-EXHAUSTED", Error, "too many live resources of one kind")                    \
    X(BufferSizeZero, 10, "BUFFER-SIZE-ZERO", Error, "a buffer of size 0")                                 \
    X(BufferBindMissing, 11, "BUFFER-BIND-MISSING", Error,                                                 \
      "a buffer bound as vertex, index, uniform or storage buffer was made without that Bind flag")       \
    X(BufferRange, 12, "BUFFER-RANGE", Error,                                                              \
      "an update, a readback or a uniform or storage range past the buffer's end")                         \
    X(BufferBindInvalid, 13, "BUFFER-BIND-INVALID", Error, "a buffer made with texture-only Bind flags")    \
    X(BufferUsage, 14, "BUFFER-USAGE", Error, "a BufferUsage value outside the enum")                      \
    X(StorageAlignment, 15, "STORAGE-ALIGNMENT", Error,                                                    \
      "a storage-buffer binding's offset not a multiple of DeviceLimits::storageBufferOffsetAlignment")    \
    X(StorageRangeTooLarge, 16, "STORAGE-RANGE-TOO-LARGE", Error,                                          \
      "a storage-buffer binding larger than DeviceLimits::maxStorageBufferRange")                          \
    X(TextureSize, 20, "TEXTURE-SIZE", Error, "width or height zero or above the device limit")           \
    X(TextureFormat, 21, "TEXTURE-FORMAT", Error, "a Format value outside the enum")                       \
    X(TextureMipLevels, 22, "TEXTURE-MIP-LEVELS", Error, "more mip levels than the size has")             \
    X(TextureBindMissing, 23, "TEXTURE-BIND-MISSING", Error,                                               \
      "a view needs a Bind flag the texture was not made with")                                            \
    X(ViewFormatMismatch, 24, "VIEW-FORMAT-MISMATCH", Error,                                               \
      "a render-target view of a depth texture or a depth-stencil view of a colour one")                   \
    X(ViewMipRange, 25, "VIEW-MIP-RANGE", Error, "a view's mip range outside the texture's levels")        \
    X(TextureHasViews, 26, "TEXTURE-HAS-VIEWS", Error, "destroying a texture whose views are alive")       \
    X(TextureBindInvalid, 27, "TEXTURE-BIND-INVALID", Error, "a texture made with buffer-only Bind flags") \
    X(TextureBindFormat, 28, "TEXTURE-BIND-FORMAT", Error,                                                 \
      "a depth format with Bind::RenderTarget or a colour format with Bind::DepthStencil")                 \
    X(TextureUpdateMip, 29, "TEXTURE-UPDATE-MIP", Error, "an update of a mip level the texture lacks")     \
    X(ProgramSourceMissing, 30, "PROGRAM-SOURCE-MISSING", Error,                                            \
      "a program with neither a compute source nor both a vertex and a fragment source")                    \
    X(ProgramCompile, 31, "PROGRAM-COMPILE", Error, "compile or link failed; the log names file and line") \
    X(ProgramStagesMixed, 32, "PROGRAM-STAGES-MIXED", Error,                                               \
      "a program with a compute source and a vertex or fragment source")                                   \
    X(PipelineProgramMissing, 40, "PIPELINE-PROGRAM-MISSING", Error, "a pipeline without a program")       \
    X(PipelineLayout, 41, "PIPELINE-LAYOUT", Error,                                                        \
      "a vertex attribute with a bad format, buffer slot or offset, or a location used twice")             \
    X(PipelineState, 42, "PIPELINE-STATE", Error,                                                          \
      "a topology, cull, compare, blend or toggle value outside its enum")                                 \
    X(PipelineProgramKind, 43, "PIPELINE-PROGRAM-KIND", Error,                                             \
      "a compute program in a graphics pipeline, or a graphics program in a compute pipeline")             \
    X(DrawNoPipeline, 50, "DRAW-NO-PIPELINE", Error, "a draw without a pipeline")                          \
    X(DrawNoTarget, 51, "DRAW-NO-TARGET", Error, "no render target and no depth target bound")             \
    X(DrawVertexBufferMissing, 52, "DRAW-VERTEX-BUFFER-MISSING", Error,                                    \
      "the pipeline reads a vertex-buffer slot with nothing bound")                                        \
    X(DrawIndexBufferMissing, 53, "DRAW-INDEX-BUFFER-MISSING", Error, "an indexed draw without an index buffer") \
    X(DrawRange, 54, "DRAW-RANGE", Error, "a draw reads vertices or indices past a buffer's end")          \
    X(DrawZeroCount, 55, "DRAW-ZERO-COUNT", Warning, "a draw of zero vertices or instances (a no-op)")     \
    X(DrawFeedbackLoop, 56, "DRAW-FEEDBACK-LOOP", Error, "a texture is both sampled and rendered to")      \
    X(TargetSizeMismatch, 60, "TARGET-SIZE-MISMATCH", Error, "bound targets differ in size")               \
    X(TargetTooMany, 61, "TARGET-TOO-MANY", Error, "more colour targets than the device allows")           \
    X(TargetSameTwice, 62, "TARGET-SAME-TWICE", Error, "one render-target view bound to two slots")        \
    X(SlotRange, 70, "SLOT-RANGE", Error, "a texture, uniform, storage or vertex-buffer slot out of range") \
    X(ViewportInvalid, 71, "VIEWPORT-INVALID", Error, "a viewport depth range outside [0,1]")              \
    X(ReadbackRange, 80, "READBACK-RANGE", Error, "a readback rectangle or mip outside the texture")       \
    X(ReadbackFormat, 81, "READBACK-FORMAT", Error, "a depth texture read as colour, or the reverse")      \
    X(CopyMismatch, 82, "COPY-MISMATCH", Error, "a copy between textures of different size or format")    \
    X(CopySameTexture, 83, "COPY-SAME-TEXTURE", Error, "a copy of a texture onto itself")                  \
    X(PresentFormat, 84, "PRESENT-FORMAT", Error, "presenting a texture that is not a colour texture")     \
    X(TimerNested, 90, "TIMER-NESTED", Error, "a timer query begun while another is running")              \
    X(TimerNotRunning, 91, "TIMER-NOT-RUNNING", Error, "a timer query ended that is not running")          \
    X(TimerNotEnded, 92, "TIMER-NOT-ENDED", Error, "the result of a timer query that has not ended")       \
    X(BackendFailure, 100, "BACKEND-FAILURE", Error, "the backend reported an error (a GL error, out of memory)") \
    X(PassRequired, 101, "PASS-REQUIRED", Error, "a draw or setViewport outside beginRenderPass/endRenderPass") \
    X(PassNesting, 102, "PASS-NESTING", Error, "a render pass begun inside a pass, or ended outside one")      \
    X(PassSwapChainMixed, 103, "PASS-SWAPCHAIN-MIXED", Error,                                               \
      "a pass onto the swap chain with a second colour or a depth attachment")                              \
    X(FrameState, 104, "FRAME-STATE", Error, "the swap chain used outside beginFrame/present, or frames nested") \
    X(TransferInPass, 105, "TRANSFER-IN-PASS", Error,                                                       \
      "a copy, readback, blit, mip generation or present inside a render pass")                             \
    X(SamplerFilter, 110, "SAMPLER-FILTER", Error, "a Filter or MipFilter value outside its enum")          \
    X(SamplerAddress, 111, "SAMPLER-ADDRESS", Error, "an AddressMode value outside the enum")               \
    X(DispatchNoPipeline, 120, "DISPATCH-NO-PIPELINE", Error, "a dispatch without a compute pipeline")      \
    X(DispatchInPass, 121, "DISPATCH-IN-PASS", Error, "a dispatch inside a render pass")                    \
    X(DispatchZeroCount, 122, "DISPATCH-ZERO-COUNT", Warning, "a dispatch of zero work groups (a no-op)")   \
    X(DispatchTooLarge, 123, "DISPATCH-TOO-LARGE", Error,                                                    \
      "more work groups in one dimension than DeviceLimits::maxComputeWorkGroups allows")

enum class ValidationError : std::uint16_t {
#define RTGI_VALIDATION_ENUM(name, number, suffix, severity, meaning) name = number,
    RTGI_VALIDATION_ERRORS(RTGI_VALIDATION_ENUM)
#undef RTGI_VALIDATION_ENUM
};

enum class ValidationSeverity : std::uint8_t { Warning, Error };

std::string_view id(ValidationError e);        // "RTGI-V-HANDLE-STALE"
std::string_view meaning(ValidationError e);   // "a required handle is zero"
ValidationSeverity severity(ValidationError e);
// Every id in the table, in table order (for tests and documentation).
std::vector<ValidationError> allValidationErrors();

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
