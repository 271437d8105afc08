#pragma once
// MD2 keyframe animation state: which named animation an entity plays, how fast, looping
// or once, and from what scene time. Everything is a function of scene time (CTimer's, or
// a fixed step headless), so animation is frame-rate independent and a headless run is
// reproducible.
//
//     AnimationState a = playMd2Animation(model.animations, "run", model.sourceName,
//                                         {.loop = true, .fps = 10, .startTime = now});
//     AnimationSample s = a.sample(sceneTime);   // frameA, frameB, blend in [0, 1)
//
// Looping: frame position p = (t - startTime) * fps wraps over the animation's count, so
// the last frame blends back into the first. Once: p is clamped to [0, count - 1] and the
// animation holds its last frame. A one-frame animation (or a one-frame model) always
// samples {first, first, 0}. fps <= 0 or not finite freezes the animation at its first
// frame.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "model/C3DModel.h"   // rtgi::Animation

namespace rtgi {

// What the GPU (or the CPU reference) needs per instance per frame.
struct AnimationSample {
    std::uint32_t frameA = 0, frameB = 0;   // absolute frame indices into the model
    float blend = 0.0f;                     // 0: frameA, 1: frameB
};

struct AnimationOptions {
    bool loop = true;
    float fps = 9.0f;          // Quake II plays MD2 keyframes at about 10 Hz
    double startTime = 0.0;    // scene seconds when frame `first` shows; shifts the phase
};

struct AnimationState {
    std::string name;          // the animation's name, for messages and tools
    int first = 0, count = 1;  // frames [first, first + count) of the model
    bool loop = true;
    float fps = 9.0f;
    double startTime = 0.0;

    AnimationSample sample(double sceneTime) const;
};

// Finds `name` in `animations` (as C3DModel::animations lists them). Throws rtgi::Error
// naming the model and listing the available names when there is no such animation.
AnimationState playMd2Animation(const std::vector<Animation>& animations, std::string_view name,
                                const std::string& modelName, const AnimationOptions& options = {});

// "stand, run, attack" (in file order), for messages and --help texts.
std::string animationNames(const std::vector<Animation>& animations);

} // namespace rtgi
