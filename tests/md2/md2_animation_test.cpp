// Animation state: names, looping, once, phases; no GPU needed.
#include <gtest/gtest.h>

#include "Writers.h"
#include "core/Error.h"
#include "model/CMd2Model.h"
#include "scene/MD2Animation.h"

namespace rtgi {
namespace {

std::vector<Animation> playerAnimations() { return {{"stand", 0, 40}, {"run", 40, 6}, {"attack", 46, 8}}; }

TEST(Md2Animation, FindsByName) {
    AnimationState s = playMd2Animation(playerAnimations(), "run", "player.md2", {.fps = 10});
    EXPECT_EQ(s.first, 40);
    EXPECT_EQ(s.count, 6);
    const AnimationSample a = s.sample(0.25);   // 2.5 frames in
    EXPECT_EQ(a.frameA, 42u);
    EXPECT_EQ(a.frameB, 43u);
    EXPECT_NEAR(a.blend, 0.5f, 1e-6f);
}

TEST(Md2Animation, UnknownNameIsAClearError) {
    try {
        playMd2Animation(playerAnimations(), "dance", "models/player.md2");
        FAIL() << "no error for an unknown animation";
    } catch (const Error& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("models/player.md2"), std::string::npos) << m;
        EXPECT_NE(m.find("dance"), std::string::npos) << m;
        EXPECT_NE(m.find("stand, run, attack"), std::string::npos) << m;
    }
}

TEST(Md2Animation, LoopsFromLastToFirst) {
    AnimationState s = playMd2Animation(playerAnimations(), "run", "p", {.loop = true, .fps = 10});
    const AnimationSample a = s.sample(0.55);   // 5.5 frames: last (45) halfway back to first (40)
    EXPECT_EQ(a.frameA, 45u);
    EXPECT_EQ(a.frameB, 40u);
    EXPECT_NEAR(a.blend, 0.5f, 1e-5f);
    const AnimationSample b = s.sample(0.6 + 0.25);   // a whole loop later: as at 0.25
    EXPECT_EQ(b.frameA, 42u);
    EXPECT_EQ(b.frameB, 43u);
    // Before the start time the loop runs backwards in time, still inside the range.
    const AnimationSample c = s.sample(-0.05);
    EXPECT_EQ(c.frameA, 45u);
    EXPECT_EQ(c.frameB, 40u);
    EXPECT_NEAR(c.blend, 0.5f, 1e-5f);
}

TEST(Md2Animation, OnceHoldsTheLastFrame) {
    AnimationState s = playMd2Animation(playerAnimations(), "attack", "p", {.loop = false, .fps = 10, .startTime = 2.0});
    EXPECT_EQ(s.sample(1.0).frameA, 46u);               // before the start: the first frame
    EXPECT_EQ(s.sample(2.0 + 0.35).frameA, 49u);
    EXPECT_EQ(s.sample(100.0).frameA, 53u);
    EXPECT_EQ(s.sample(100.0).frameB, 53u);
    EXPECT_EQ(s.sample(100.0).blend, 0.0f);
}

TEST(Md2Animation, DegenerateCasesSampleTheFirstFrame) {
    std::vector<Animation> one{{"stand", 0, 1}};
    AnimationState s = playMd2Animation(one, "stand", "p");
    for (double t : {0.0, 0.3, 1e9, -5.0}) {
        const AnimationSample a = s.sample(t);
        EXPECT_EQ(a.frameA, 0u);
        EXPECT_EQ(a.frameB, 0u);
        EXPECT_EQ(a.blend, 0.0f);
    }
    AnimationState frozen = playMd2Animation(playerAnimations(), "run", "p", {.fps = 0});
    EXPECT_EQ(frozen.sample(3.3).frameA, 40u);
    AnimationState nan = playMd2Animation(playerAnimations(), "run", "p", {.fps = 10});
    EXPECT_EQ(nan.sample(std::numeric_limits<double>::quiet_NaN()).frameA, 40u);
}

TEST(Md2Animation, FrameRateIndependent) {
    // The sample depends on scene time alone: 60 steps of 1/60 s and 7 steps of 1/7 s land
    // on the same frame and blend at t = 1 s.
    AnimationState s = playMd2Animation(playerAnimations(), "stand", "p", {.fps = 9.5f});
    double t60 = 0, t7 = 0;
    for (int i = 0; i < 60; ++i) t60 += 1.0 / 60.0;
    for (int i = 0; i < 7; ++i) t7 += 1.0 / 7.0;
    const AnimationSample a = s.sample(t60), b = s.sample(t7);
    EXPECT_EQ(a.frameA, b.frameA);
    EXPECT_NEAR(a.blend, b.blend, 1e-6f);
    EXPECT_EQ(a.frameA, 9u);
    EXPECT_NEAR(a.blend, 0.5f, 1e-5f);
}

TEST(Md2Animation, NamesOfARealFileLoad) {
    C3DModel m = CMd2Model(test::makeMd2({.numFrames = 5}), "t.md2");
    EXPECT_EQ(animationNames(m.animations), "stand, run");
    EXPECT_THROW(playMd2Animation(m.animations, "walk", m.sourceName), Error);
}

} // namespace
} // namespace rtgi
