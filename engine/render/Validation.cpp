#include "render/Validation.h"

#include <algorithm>

#include "core/Log.h"

namespace rtgi::render {

std::string_view id(ValidationError e) {
    switch (e) {
    case ValidationError::None: return "RTGI-V-NONE";
    case ValidationError::HandleNull: return "RTGI-V-HANDLE-NULL";
    case ValidationError::HandleStale: return "RTGI-V-HANDLE-STALE";
    case ValidationError::PoolExhausted: return "RTGI-V-POOL-EXHAUSTED";
    case ValidationError::BufferSizeZero: return "RTGI-V-BUFFER-SIZE-ZERO";
    case ValidationError::BufferBindMissing: return "RTGI-V-BUFFER-BIND-MISSING";
    case ValidationError::BufferRange: return "RTGI-V-BUFFER-RANGE";
    case ValidationError::TextureSize: return "RTGI-V-TEXTURE-SIZE";
    case ValidationError::TextureFormat: return "RTGI-V-TEXTURE-FORMAT";
    case ValidationError::TextureMipLevels: return "RTGI-V-TEXTURE-MIP-LEVELS";
    case ValidationError::TextureBindMissing: return "RTGI-V-TEXTURE-BIND-MISSING";
    case ValidationError::ViewFormatMismatch: return "RTGI-V-VIEW-FORMAT-MISMATCH";
    case ValidationError::ViewMipRange: return "RTGI-V-VIEW-MIP-RANGE";
    case ValidationError::TextureHasViews: return "RTGI-V-TEXTURE-HAS-VIEWS";
    case ValidationError::ProgramSourceMissing: return "RTGI-V-PROGRAM-SOURCE-MISSING";
    case ValidationError::ProgramCompile: return "RTGI-V-PROGRAM-COMPILE";
    case ValidationError::ProgramSlotRange: return "RTGI-V-PROGRAM-SLOT-RANGE";
    case ValidationError::PipelineProgramMissing: return "RTGI-V-PIPELINE-PROGRAM-MISSING";
    case ValidationError::PipelineLayout: return "RTGI-V-PIPELINE-LAYOUT";
    case ValidationError::DrawNoPipeline: return "RTGI-V-DRAW-NO-PIPELINE";
    case ValidationError::DrawNoTarget: return "RTGI-V-DRAW-NO-TARGET";
    case ValidationError::DrawVertexBufferMissing: return "RTGI-V-DRAW-VERTEX-BUFFER-MISSING";
    case ValidationError::DrawIndexBufferMissing: return "RTGI-V-DRAW-INDEX-BUFFER-MISSING";
    case ValidationError::DrawRange: return "RTGI-V-DRAW-RANGE";
    case ValidationError::DrawZeroCount: return "RTGI-V-DRAW-ZERO-COUNT";
    case ValidationError::TargetSizeMismatch: return "RTGI-V-TARGET-SIZE-MISMATCH";
    case ValidationError::TargetTooMany: return "RTGI-V-TARGET-TOO-MANY";
    case ValidationError::TargetSameTwice: return "RTGI-V-TARGET-SAME-TWICE";
    case ValidationError::SlotRange: return "RTGI-V-SLOT-RANGE";
    case ValidationError::ViewportInvalid: return "RTGI-V-VIEWPORT-INVALID";
    case ValidationError::ReadbackRange: return "RTGI-V-READBACK-RANGE";
    case ValidationError::ReadbackFormat: return "RTGI-V-READBACK-FORMAT";
    case ValidationError::CopyMismatch: return "RTGI-V-COPY-MISMATCH";
    case ValidationError::TimerState: return "RTGI-V-TIMER-STATE";
    case ValidationError::BackendFailure: return "RTGI-V-BACKEND-FAILURE";
    case ValidationError::PassRequired: return "RTGI-V-PASS-REQUIRED";
    case ValidationError::PassNesting: return "RTGI-V-PASS-NESTING";
    case ValidationError::PassSwapChainMixed: return "RTGI-V-PASS-SWAPCHAIN-MIXED";
    case ValidationError::FrameState: return "RTGI-V-FRAME-STATE";
    }
    return "RTGI-V-UNKNOWN";
}

bool CValidation::fail(ValidationError e, std::string_view detail) {
    errors_.push_back(e);
    // Keep the record bounded: a per-frame mistake must not grow memory without end.
    if (errors_.size() > 4096) errors_.erase(errors_.begin(), errors_.begin() + 2048);
    std::string line(id(e));
    line += ": ";
    line += detail;
    if (e == ValidationError::DrawZeroCount) logWarning(line);
    else logError(line);
    return false;
}

std::size_t CValidation::count(ValidationError e) const {
    return std::size_t(std::count(errors_.begin(), errors_.end(), e));
}

} // namespace rtgi::render
