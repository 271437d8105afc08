// Temporal accumulation, motion vectors and the edge-aware denoise on the GL backend,
// read back as pixels (CAODenoiser.h, CAORenderer.h):
//  - a still view converges: the frame-to-frame change dies out and the accumulation of
//    few-sample SSAO (its noise tile turned each frame) comes nearer a 256-sample frame
//    than one frame does;
//  - a moving sphere leaves no trail: where it was two frames ago, the accumulated AO is
//    the crease's own since it came out, as renders without history give it;
//  - a panning camera's history follows its surfaces through the motion vectors;
//  - each history check holds alone: a card sliding in front of a crease (same normal as
//    the wall it uncovers: the depth check) and a card that tips over in place (same depth
//    as its history: the normal check);
//  - motion vectors are zero for a still scene and equal the screen displacement of a
//    translated object and of a moved camera;
//  - the denoise keeps depth edges (a far wall beside a pillar keeps its occlusion) and
//    lowers the noise on a flat floor.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "AOTestCases.h"
#include "ao/CAODenoiser.h"

namespace rtgi::test {
namespace {
using namespace rtgi::ao;

constexpr std::uint32_t kSize = 96;

double meanAbsDifference(const std::vector<float>& a, const std::vector<float>& b) {
    EXPECT_EQ(a.size(), b.size());
    double sum = 0;
    for (std::size_t i = 0; i < a.size(); ++i) sum += std::abs(double(a[i]) - double(b[i]));
    return a.empty() ? 0.0 : sum / double(a.size());
}

double rmse(const std::vector<float>& a, const std::vector<float>& b) {
    double sum = 0;
    for (std::size_t i = 0; i < a.size(); ++i) sum += (double(a[i]) - double(b[i])) * (double(a[i]) - double(b[i]));
    return a.empty() ? 0.0 : std::sqrt(sum / double(a.size()));
}

// A floor, a back wall, a box against the wall and a sphere on the floor: creases and
// contact shadows, seen from the front and above.
void cornerScene(COffscreenRenderer& r) {
    r.resetScene();
    r.add(makePlane(8, 8, 2));
    r.add(makePlane(8, 4, 2), {0, 2, -1.5f}, rotationX(90));
    r.add(makeBox({0.8f, 0.8f, 0.8f}), {-0.8f, 0.4f, -1.0f});
    r.add(makeSphere(0.4f, 24, 12), {0.7f, 0.4f, -0.2f});
    r.camera().setPerspective(glm::radians(60.0f), 0.1f, 50.0f);
    r.camera().lookAt({0, 1.6f, 2.6f}, {0, 0.4f, -0.8f});
}

class Temporal : public ::testing::Test {
protected:
    void SetUp() override {
        rig_ = std::make_unique<TestRenderer>("gl", kSize, kSize);
        RTGI_REQUIRE_RENDERER(*rig_);
        r_ = &**rig_;
    }
    void TearDown() override {
        if (r_) {
            EXPECT_EQ(r_->device().validation().count(), 0u);
        }
    }
    std::vector<float> occlusion() { return r_->occlusion().pixels; }
    // Frames 0 .. frames - 1 with history from the first, place(k) setting the scene and
    // camera of frame k: each frame's depth, and the last frame's accumulated occlusion.
    struct Accumulated {
        std::vector<std::vector<float>> depth;
        std::vector<float> occlusion;
    };
    Accumulated accumulate(const AOSettings& s, int frames, const std::function<void(int)>& place) {
        r_->ao().setSettings(s);
        r_->ao().resetHistory();
        Accumulated a;
        for (int k = 0; k < frames; ++k) {
            place(k);
            r_->renderFrame(double(k));
            a.depth.push_back(r_->depth().pixels);
            a.occlusion = occlusion();
        }
        return a;
    }
    // The same frames each rendered without history: what they hold of their own.
    std::vector<std::vector<float>> withoutHistory(AOSettings s, int frames, const std::function<void(int)>& place) {
        s.temporal = false;
        std::vector<std::vector<float>> raw;
        for (int k = 0; k < frames; ++k) {
            place(k);
            r_->render(s, double(k));
            raw.push_back(occlusion());
        }
        return raw;
    }

    // A floor, a wall half a unit behind the crease, and a sphere (out of view, for the
    // caller to move along the crease): returns the sphere's node.
    CSceneNode& sphereBeforeACrease() {
        r_->resetScene();
        r_->add(makePlane(8, 8, 2));
        r_->add(makePlane(8, 4, 2), {0, 2, -0.5f}, rotationX(90));
        CSceneNode& sphere = r_->add(makeSphere(0.25f, 24, 12), {100, 0, 0});
        r_->camera().setPerspective(glm::radians(60.0f), 0.1f, 50.0f);
        r_->camera().lookAt({0, 1.0f, 2.5f}, {0, 0.1f, -0.5f});
        return sphere;
    }

    std::unique_ptr<TestRenderer> rig_;
    COffscreenRenderer* r_ = nullptr;
};

TEST_F(Temporal, AStillViewConvergesTowardsTheManySampleResult) {
    cornerScene(*r_);
    const AOSettings s{.method = AOMethod::SSAO, .samples = 8, .radius = 0.5f, .temporal = true};
    auto accumulated = [&](int frames) {
        r_->render(s, 0.0, frames);
        EXPECT_EQ(r_->ao().sequenceFrame(), std::uint64_t(frames));
        return occlusion();
    };
    const std::vector<float> one = accumulated(1), two = accumulated(2);
    const std::vector<float> many = accumulated(64), next = accumulated(65);
    r_->render({.method = AOMethod::SSAO, .samples = 256, .radius = 0.5f, .temporal = false});
    const std::vector<float> reference = occlusion();
    r_->render({.method = AOMethod::SSAO, .samples = 8, .radius = 0.5f, .temporal = false});
    const std::vector<float> still = occlusion();

    const double firstChange = meanAbsDifference(one, two), lastChange = meanAbsDifference(many, next);
    const double errorOne = rmse(one, reference), errorMany = rmse(many, reference);
    std::printf("[ info     ] frame-to-frame change: frames 1->2 %.5f, 64->65 %.5f; RMSE against 256 samples: "
                "1 frame %.4f, 64 frames %.4f\n",
                firstChange, lastChange, errorOne, errorMany);
    EXPECT_EQ(one, still) << "the first frame of an accumulation is the technique's own frame";
    EXPECT_GT(firstChange, 0.005) << "the noise tile must turn per frame under temporal accumulation";
    EXPECT_LT(lastChange, 0.1 * firstChange);
    EXPECT_LT(lastChange, 0.003);
    EXPECT_LT(errorMany, 0.7 * errorOne);
    // And the accumulation is repeatable: the same frame count gives the same picture.
    EXPECT_EQ(accumulated(2), two);
}

TEST_F(Temporal, AMovingSphereLeavesNoTrail) {
    // A sphere floats along the dark crease of a floor and a wall, half a unit in front of
    // it: the crease it uncovers is far more occluded than the sphere that hid it.
    CSceneNode& sphere = sphereBeforeACrease();
    // HAAO near does not vary per frame: whatever differs from a render without history
    // is what the history carried over.
    const AOSettings on{.method = AOMethod::HAAONear, .samples = 32, .radius = 0.6f, .temporal = true};
    AOSettings off = on;
    off.temporal = false;
    r_->render(off);
    const std::vector<float> background = r_->depth().pixels;
    constexpr int kFrames = 12;
    auto place = [&](int k) {
        sphere.setTranslation({-1.2f + 0.12f * float(k), 0.4f, 0.1f});
        r_->scene().update(double(k));
    };
    const auto [depth, accumulated] = accumulate(on, kFrames, place);
    const std::vector<std::vector<float>> raw = withoutHistory(on, kFrames, place);
    auto onSphere = [&](int f, std::size_t i) { return depth[std::size_t(f)][i] < background[i] - 0.05f; };
    // Where the sphere was two frames ago, and not since, the history must have started
    // again when the crease came out: the last two frames of the crease, averaged, with
    // nothing of the sphere's occlusion (raw[k - 2]) in it. Where it was last frame only,
    // this frame's alone.
    const int k = kFrames - 1;
    std::size_t uncovered = 0, uncoveredNow = 0;
    double worst = 0, worstNow = 0, carried = 0;
    for (std::size_t i = 0; i < accumulated.size(); ++i) {
        const double now = raw[std::size_t(k)][i], last = raw[std::size_t(k - 1)][i];
        if (onSphere(k - 1, i) && !onSphere(k, i)) {
            ++uncoveredNow;
            worstNow = std::max(worstNow, std::abs(double(accumulated[i]) - now));
        }
        if (!onSphere(k - 2, i) || onSphere(k - 1, i) || onSphere(k, i)) continue;
        ++uncovered;
        worst = std::max(worst, std::abs(double(accumulated[i]) - 0.5 * (now + last)));
        carried += std::abs(double(raw[std::size_t(k - 2)][i]) - 0.5 * (now + last));
    }
    ASSERT_GT(uncovered, 30u) << "the sphere must uncover a band of the crease";
    ASSERT_GT(uncoveredNow, 30u);
    carried /= double(uncovered);
    std::printf("[ info     ] %zu pixels uncovered last frame: worst |accumulated - two frames without history| %.4f; "
                "%zu uncovered this frame: worst |accumulated - this frame| %.4f; a trail would be off by %.4f\n",
                uncovered, worst, uncoveredNow, worstNow, carried);
    EXPECT_GT(carried, 0.05) << "the sphere's occlusion must differ from the crease's for a trail to show";
    // fp16 storage of the raw frames, fp32 history: a few 1e-4.
    EXPECT_LT(worst, 0.002) << "the sphere's history stayed behind it";
    EXPECT_LT(worstNow, 0.002) << "the sphere's history stayed behind it";
}

// The same moving sphere with the methods that trace the scene, whose rays change every frame:
// the test is statistical. Where the sphere was last frame and not now, the accumulated AO's
// mean over those pixels must be the crease's own (this frame's and the last's, rendered
// without history), not the sphere's: a trail would shift the mean by what the sphere's
// occlusion differs from the crease's.
class TemporalSceneRays : public Temporal, public ::testing::WithParamInterface<AOMethod> {};

TEST_P(TemporalSceneRays, AMovingSphereLeavesNoTrail) {
    CSceneNode& sphere = sphereBeforeACrease();
    const AOSettings on{.method = GetParam(), .samples = 128, .radius = 0.6f, .blur = false, .denoise = false, .temporal = true};
    AOSettings off = on;
    off.temporal = false;
    r_->render(off);
    const std::vector<float> background = r_->depth().pixels;
    constexpr int kFrames = 6;
    auto place = [&](int k) {
        sphere.setTranslation({-0.6f + 0.12f * float(k), 0.4f, 0.1f});
        r_->scene().update(double(k));
    };
    const auto [depth, accumulated] = accumulate(on, kFrames, place);
    const std::vector<std::vector<float>> raw = withoutHistory(on, kFrames, place);
    auto onSphere = [&](int f, std::size_t i) { return depth[std::size_t(f)][i] < background[i] - 0.05f; };
    const int k = kFrames - 1;
    std::size_t uncovered = 0;
    double shift = 0, carried = 0;
    for (std::size_t i = 0; i < accumulated.size(); ++i) {
        if (!onSphere(k - 1, i) || onSphere(k, i)) continue;
        const double fresh = raw[std::size_t(k)][i];
        ++uncovered;
        shift += double(accumulated[i]) - fresh;
        carried += double(raw[std::size_t(k - 1)][i]) - fresh;
    }
    ASSERT_GT(uncovered, 30u) << "the sphere must uncover a band of the crease";
    shift /= double(uncovered);
    carried /= double(uncovered);
    std::printf("[ info     ] %s: %zu pixels uncovered this frame: mean accumulated - this frame %+.4f; a trail would be %+.4f\n",
                std::string(toString(GetParam())).c_str(), uncovered, shift, carried);
    EXPECT_GT(std::abs(carried), 0.05) << "the sphere's occlusion must differ from the crease's for a trail to show";
    EXPECT_LT(std::abs(shift), 0.25 * std::abs(carried)) << "the sphere's history stayed behind it";
}

INSTANTIATE_TEST_SUITE_P(Methods, TemporalSceneRays, ::testing::Values(AOMethod::RTAO, AOMethod::Hybrid),
                         [](const auto& i) { return std::string(toString(i.param)); });

// HAAO near is the same every frame for the same view: what an accumulated frame differs from
// a frame rendered without history by is what the history carried over.
const AOSettings kSteadyTemporal{.method = AOMethod::HAAONear, .samples = 32, .radius = 0.6f, .temporal = true};

AOSettings historyOff(AOSettings s) {
    s.temporal = false;
    return s;
}

TEST_F(Temporal, AMovingCameraReprojectsItsHistory) {
    // An orthographic camera pans sideways past the corner scene by exactly 4 pixels a frame
    // (the noise tile's period): each surface point is then seen with the same samples every
    // frame, so the frames without history are the same picture shifted, and the history,
    // reprojected through the motion vectors, must hold the pixel's own surface: the
    // accumulation equals the average of that point's frames. A history read where the pixel
    // is now, not where its surface was, averages what the pixel swept over instead.
    cornerScene(*r_);
    constexpr int kFrames = 8, kShift = 4;
    constexpr float kUnitsPerPixel = 0.05f;
    r_->camera().setOrtho(kUnitsPerPixel * float(kSize), 0.1f, 50.0f);
    auto look = [&](int k) {
        const glm::vec3 step(kUnitsPerPixel * float(kShift * k), 0.0f, 0.0f);
        r_->camera().lookAt(glm::vec3(-0.6f, 1.6f, 2.6f) + step, glm::vec3(-0.6f, 0.4f, -0.8f) + step);
    };
    r_->scene().update(0.0);
    const std::vector<float> accumulated = accumulate(kSteadyTemporal, kFrames, look).occlusion;
    const FloatImage history = r_->readFloat(r_->ao().historyTexture(), 4);
    const std::vector<std::vector<float>> raw = withoutHistory(kSteadyTemporal, kFrames, look);
    // The scene moves left on screen: what is at x now was at x + kShift a frame ago.
    const int n = int(kSize), last = kFrames - 1;
    auto at = [&](int frame, int x, int y) { return raw[std::size_t(frame)][std::size_t(y) * kSize + std::size_t(x)]; };
    double worst = 0, swept = 0;
    std::size_t pixels = 0;
    for (int y = 0; y < n; ++y)
        for (int x = 0; x + kShift * last < n; ++x) {
            const std::size_t i = std::size_t(y) * kSize + std::size_t(x);
            if (history.pixels[i * 4 + 1] < float(kFrames) - 0.5f) continue;   // background, or history restarted
            double followed = 0, stayed = 0;
            for (int f = 0; f < kFrames; ++f) {
                followed += at(f, x + kShift * (last - f), y) / double(kFrames);
                stayed += at(f, x, y) / double(kFrames);
            }
            worst = std::max(worst, std::abs(double(accumulated[i]) - followed));
            swept += std::abs(stayed - followed);
            ++pixels;
        }
    ASSERT_GT(pixels, 1000u) << "the pan must keep the history of what stays in view";
    swept /= double(pixels);
    std::printf("[ info     ] %zu pixels in view for all %d frames of the pan: worst |accumulated - the average of "
                "their surface's frames| %.4f; a history left at its pixel: %.4f off on average\n",
                pixels, kFrames, worst, swept);
    EXPECT_GT(swept, 0.01) << "the pan must sweep pixels over AO that differs";
    // fp16 motion and AO, fp32 history: measured 0.003 at most.
    EXPECT_LT(worst, 0.008) << "the history did not follow its surface";
}

TEST_F(Temporal, ACardSlidingInFrontOfACreaseLeavesNoTrailOnTheWallBehind) {
    // A card parallel to the wall, 0.3 in front of it, slides sideways over the floor-wall
    // crease, 4 pixels a frame under an orthographic camera (as the pan above). The wall it
    // uncovers faces the way the card did, so only the depth check can tell that its
    // history (the card's) is another surface's; the card's own pixels keep the card's.
    r_->resetScene();
    r_->add(makePlane(8, 8, 2));
    r_->add(makePlane(8, 4, 2), {0, 2, -0.5f}, rotationX(90));
    CSceneNode& card = r_->add(makeBox({1.0f, 0.6f, 0.02f}), {100, 0, 0});
    constexpr int kFrames = 8, kShift = 4;
    constexpr float kUnitsPerPixel = 0.05f;
    r_->camera().setOrtho(kUnitsPerPixel * float(kSize), 0.1f, 50.0f);
    r_->camera().lookAt({0, 0.8f, 2.5f}, {0, 0.2f, -0.5f});
    r_->render(historyOff(kSteadyTemporal));
    const std::vector<float> background = r_->depth().pixels;
    auto place = [&](int k) {
        card.setTranslation({-1.4f + kUnitsPerPixel * float(kShift * k), 0.35f, -0.2f});
        r_->scene().update(double(k));
    };
    const auto [depth, accumulated] = accumulate(kSteadyTemporal, kFrames, place);
    const FloatImage history = r_->readFloat(r_->ao().historyTexture(), 4);
    const std::vector<std::vector<float>> raw = withoutHistory(kSteadyTemporal, kFrames, place);
    auto onCard = [&](int f, std::size_t i) { return depth[std::size_t(f)][i] < background[i] - 0.1f; };
    const int last = kFrames - 1, n = int(kSize);
    std::size_t uncovered = 0, cardPixels = 0;
    double worst = 0, carried = 0, worstCard = 0;
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            const std::size_t i = std::size_t(y) * kSize + std::size_t(x);
            const double now = raw[std::size_t(last)][i];
            if (onCard(last, i) && history.pixels[i * 4 + 1] >= float(kFrames) - 0.5f) {
                // On the card since the first frame: the average of that card point's frames
                // (it was kShift pixels to the left a frame ago).
                double followed = 0;
                for (int f = 0; f < kFrames; ++f)
                    followed += raw[std::size_t(f)][i - std::size_t(kShift * (last - f))] / double(kFrames);
                worstCard = std::max(worstCard, std::abs(double(accumulated[i]) - followed));
                ++cardPixels;
            }
            if (onCard(last, i) || !onCard(last - 1, i)) continue;
            ++uncovered;
            worst = std::max(worst, std::abs(double(accumulated[i]) - now));
            carried = std::max(carried, std::abs(double(raw[std::size_t(last - 1)][i]) - now));
        }
    ASSERT_GT(uncovered, 30u) << "the card must uncover a band of the wall";
    ASSERT_GT(cardPixels, 100u) << "the card must keep its own history";
    std::printf("[ info     ] %zu wall pixels uncovered this frame: worst |accumulated - this frame| %.4f (a trail: up "
                "to %.4f); %zu card pixels: worst |accumulated - the average of their frames| %.4f\n",
                uncovered, worst, carried, cardPixels, worstCard);
    EXPECT_GT(carried, 0.1) << "the card's occlusion must differ from the crease's for a trail to show";
    EXPECT_LT(worst, 0.002) << "the card's history stayed on the wall behind it";
    EXPECT_LT(worstCard, 0.008) << "the card lost or mixed its own history";
}

TEST_F(Temporal, ACardThatTurnsInPlaceStartsItsHistoryAgain) {
    // A card stands upright in front of a floor for a few frames, then tips forward: every
    // point of it stays where it was, at the depth its motion says, so only the normal check
    // can tell that the occlusion it had upright (open sky) is not what it has now (the floor).
    const AOSettings kTip{.method = AOMethod::HAAOCombined, .samples = 32, .radius = 0.6f, .temporal = true};
    r_->resetScene();
    r_->add(makePlane(8, 8, 2));
    CSceneNode& card = r_->add(makeBox({0.9f, 0.9f, 0.02f}), {0, 0.6f, 0});
    r_->camera().setPerspective(glm::radians(60.0f), 0.1f, 50.0f);
    r_->camera().lookAt({0, 0.9f, 2.2f}, {0, 0.45f, 0});
    r_->render(historyOff(kTip));
    const std::vector<float> background = r_->depth().pixels;
    r_->ao().setSettings(kTip);
    r_->ao().resetHistory();
    constexpr int kUpright = 6;
    for (int k = 0; k <= kUpright; ++k) {
        card.setRotation(rotationX(k == kUpright ? 50.0f : 0.0f));
        r_->scene().update(double(k));
        r_->renderFrame(double(k));
    }
    const std::vector<float> accumulated = occlusion(), depth = r_->depth().pixels;
    r_->render(historyOff(kTip), double(kUpright));
    const std::vector<float> now = occlusion();
    card.setRotation(rotationX(0.0f));
    r_->scene().update(double(kUpright - 1));
    r_->render(historyOff(kTip), double(kUpright - 1));
    const std::vector<float> upright = occlusion();
    std::size_t pixels = 0;
    double worst = 0, change = 0;
    for (std::size_t i = 0; i < now.size(); ++i) {
        if (!(depth[i] < background[i] - 0.05f) || !(background[i] > 0)) continue;   // the card, over the floor
        ++pixels;
        worst = std::max(worst, std::abs(double(accumulated[i]) - now[i]));
        change += std::abs(double(upright[i]) - now[i]);
    }
    ASSERT_GT(pixels, 200u);
    change /= double(pixels);
    std::printf("[ info     ] %zu card pixels after it tipped: worst |accumulated - this frame| %.4f; its occlusion "
                "changed by %.4f on average\n",
                pixels, worst, change);
    EXPECT_GT(change, 0.05) << "tipping the card must change its occlusion";
    EXPECT_LT(worst, 0.002) << "the card kept the history of how it stood";
}

TEST_F(Temporal, AShadowThatAppearsInAStillViewFadesInWithinAFewCaps) {
    // A still view accumulates kTemporalFrameCap frames and more; then a box is put down on
    // the floor. The floor keeps its history (the same surface, where it was), so its new
    // contact shadow fades in as an exponential average over about the cap's frames, not as
    // the average of every frame since the start, which would take as long again to show.
    cornerScene(*r_);
    CSceneNode& box = r_->add(makeBox({0.6f, 0.6f, 0.6f}), {100, 0, 0});
    constexpr int kBefore = 2 * ao::kTemporalFrameCap, kAfter = 3 * ao::kTemporalFrameCap;
    auto place = [&](int k) {
        box.setTranslation(k < kBefore ? glm::vec3(100, 0, 0) : glm::vec3(0.3f, 0.3f, 0.4f));
        r_->scene().update(double(k));
    };
    const std::vector<float> accumulated = accumulate(kSteadyTemporal, kBefore + kAfter, place).occlusion;
    const std::vector<float> floorBefore = withoutHistory(kSteadyTemporal, 1, place)[0];
    place(kBefore);
    r_->render(historyOff(kSteadyTemporal), double(kBefore));
    const std::vector<float> after = occlusion();
    const std::vector<glm::vec3> world = worldPositions(*r_);
    double worstLeft = 0;
    std::size_t shadowed = 0;
    for (std::size_t i = 0; i < after.size(); ++i) {
        const double change = double(after[i]) - floorBefore[i];
        if (std::isnan(world[i].x) || std::abs(world[i].y) > 1e-3f || change < 0.05) continue;   // the floor's new shadow
        ++shadowed;
        worstLeft = std::max(worstLeft, std::abs(double(accumulated[i]) - after[i]) / change);
    }
    ASSERT_GT(shadowed, 50u) << "the box must shadow the floor";
    // (1 - 1/32)^96 = 0.047 of the change is left; an average of all 160 frames leaves 0.4.
    std::printf("[ info     ] %zu floor pixels in the new shadow: at most %.3f of the change still to come after %d frames\n",
                shadowed, worstLeft, kAfter);
    EXPECT_LT(worstLeft, 0.1) << "the history is not capped: a still view stops responding to change";
}

// The history's frame count over the pixels of a surface picked by `keep` (its depth, its
// pixel), after the last frame: the fraction that holds at least `frames`.
double fractionHolding(const FloatImage& history, const std::vector<float>& depth, float frames,
                       const std::function<bool(std::size_t, float)>& keep) {
    std::size_t pixels = 0, holding = 0;
    for (std::size_t i = 0; i < depth.size(); ++i) {
        if (!(depth[i] > 0) || !keep(i, depth[i])) continue;
        ++pixels;
        if (history.pixels[i * 4 + 1] >= frames - 0.5f) ++holding;
    }
    EXPECT_GT(pixels, 200u);
    return pixels ? double(holding) / double(pixels) : 0.0;
}

TEST_F(Temporal, ABoxComingTowardsTheCameraKeepsItsHistory) {
    // A box nears the camera 5 % of its distance a frame, more than the depth tolerance: only
    // the depth its motion says it had (the motion target's z) matches its history.
    cornerScene(*r_);
    CSceneNode& box = r_->add(makeBox({0.6f, 0.6f, 0.6f}), {0.0f, 1.2f, 0.0f});
    r_->ao().setSettings(kSteadyTemporal);
    r_->ao().resetHistory();
    constexpr int kFrames = 6;
    const glm::vec3 eye(0, 1.6f, 2.6f), start(0.0f, 1.2f, 0.0f);
    for (int k = 0; k < kFrames; ++k) {
        box.setTranslation(eye + (start - eye) * std::pow(0.95f, float(k)));
        r_->scene().update(double(k));
        r_->renderFrame(double(k));
    }
    const FloatImage history = r_->readFloat(r_->ao().historyTexture(), 4);
    const std::vector<float> depth = r_->depth().pixels;
    const float boxDepth = glm::length(box.translation() - eye);
    const double holding = fractionHolding(history, depth, float(kFrames),
                                           [&](std::size_t, float d) { return d < boxDepth; });
    std::printf("[ info     ] %.1f %% of the box's pixels hold all %d frames\n", 100.0 * holding, kFrames);
    EXPECT_GT(holding, 0.8) << "the box's history was taken for another surface's";
}

TEST_F(Temporal, ATurningCameraKeepsTheHistoryOfWhatItStillSees) {
    // The camera swings 40 degrees around the corner scene in one frame: every view-space
    // normal turns by as much, so the history's normals must be compared in one view.
    cornerScene(*r_);
    r_->ao().setSettings(kSteadyTemporal);
    r_->ao().resetHistory();
    r_->scene().update(0.0);
    constexpr int kFrames = 5;
    const glm::vec3 target(0, 0.4f, -0.8f);
    for (int k = 0; k < kFrames; ++k) {
        const float yaw = glm::radians(k == kFrames - 1 ? 20.0f : -20.0f);
        r_->camera().lookAt(target + glm::vec3(3.4f * std::sin(yaw), 1.2f, 3.4f * std::cos(yaw)), target);
        r_->renderFrame(0.0);
    }
    const FloatImage history = r_->readFloat(r_->ao().historyTexture(), 4);
    const std::vector<float> depth = r_->depth().pixels;
    const std::vector<glm::vec3> world = worldPositions(*r_);
    // The back wall's middle, in view from both sides. (The floor would not do: a turn about
    // the vertical leaves its view-space normal as it was.)
    const double holding = fractionHolding(history, depth, float(kFrames), [&](std::size_t i, float) {
        const glm::vec3 p = world[i];
        return !std::isnan(p.x) && std::abs(p.z + 1.5f) < 1e-3f && std::abs(p.x) < 1.2f && p.y > 0.9f;
    });
    std::printf("[ info     ] %.1f %% of the wall's pixels hold all %d frames after the swing\n", 100.0 * holding, kFrames);
    EXPECT_GT(holding, 0.6) << "the history of surfaces still in view was dropped";
}

// Screen displacement in texture space of a world point between two view-projections.
glm::vec2 uvOf(const glm::mat4& viewProjection, const glm::vec3& p) {
    const glm::vec4 c = viewProjection * glm::vec4(p, 1.0f);
    return glm::vec2(c) / c.w * 0.5f + 0.5f;
}

class MotionVectors : public Temporal {
protected:
    glm::mat4 viewProjection() { return r_->camera().projection(1.0f) * glm::mat4(r_->camera().viewDouble()); }
    FloatImage motion() { return r_->readFloat(r_->ao().gbufferTextures().motion, 4); }
    // Every surface pixel's motion against the displacement of its world point, which
    // moved by `moved` (world space) since the last frame seen through `before`.
    void expectDisplacement(const glm::mat4& before, const glm::vec3& moved, const std::function<bool(glm::vec3)>& onIt) {
        const FloatImage m = motion();
        const std::vector<glm::vec3> world = worldPositions(*r_);
        const glm::mat4 now = viewProjection();
        std::size_t checked = 0;
        double worst = 0;
        for (int y = 0; y < m.height; ++y)
            for (int x = 0; x < m.width; ++x) {
                const glm::vec3 p = world[std::size_t(y) * kSize + std::size_t(x)];
                if (std::isnan(p.x) || !onIt(p)) continue;
                const glm::vec2 expected = uvOf(now, p) - uvOf(before, p - moved);
                const glm::vec2 got(m.at(x, y, 0), m.at(x, y, 1));
                worst = std::max(worst, double(glm::length(got - expected)) * kSize);
                ++checked;
            }
        ASSERT_GT(checked, 100u);
        std::printf("[ info     ] %zu pixels: worst motion error %.4f pixels\n", checked, worst);
        EXPECT_LT(worst, 0.05);
    }
};

TEST_F(MotionVectors, AStillSceneHasNone) {
    cornerScene(*r_);
    const AOSettings s{.method = AOMethod::SSAO, .temporal = true};
    r_->render(s, 0.0, 3);
    const FloatImage m = motion();
    ASSERT_EQ(m.width, int(kSize));
    for (std::size_t i = 0; i < m.pixels.size(); i += 4) {
        ASSERT_EQ(m.pixels[i], 0.0f) << "pixel " << i / 4;
        ASSERT_EQ(m.pixels[i + 1], 0.0f) << "pixel " << i / 4;
        ASSERT_EQ(m.pixels[i + 2], 1.0f) << "pixel " << i / 4 << ": depth unchanged";
    }
}

TEST_F(MotionVectors, ATranslatedObjectMovesByItsScreenDisplacement) {
    cornerScene(*r_);
    CSceneNode& box = r_->add(makeBox({0.5f, 0.5f, 0.5f}), {0.0f, 1.0f, 0.0f});
    r_->ao().setSettings({.method = AOMethod::SSAO, .temporal = true});
    r_->ao().resetHistory();
    r_->scene().update(0.0);
    r_->renderFrame(0.0);
    const glm::vec3 moved(0.13f, -0.07f, 0.21f);
    box.setTranslation(box.translation() + moved);
    r_->scene().update(1.0);
    r_->renderFrame(1.0);
    const glm::vec3 centre = box.translation();
    expectDisplacement(viewProjection(), moved, [&](glm::vec3 p) {
        const glm::vec3 d = glm::abs(p - centre);
        return std::max({d.x, d.y, d.z}) < 0.26f;
    });
    // The still floor around it has no motion.
    expectDisplacement(viewProjection(), glm::vec3(0.0f), [](glm::vec3 p) { return std::abs(p.y) < 1e-3f; });
}

TEST_F(MotionVectors, AMovedCameraMovesEverySurface) {
    cornerScene(*r_);
    r_->ao().setSettings({.method = AOMethod::SSAO, .temporal = true});
    r_->ao().resetHistory();
    r_->scene().update(0.0);
    r_->renderFrame(0.0);
    const glm::mat4 before = viewProjection();
    r_->camera().lookAt({0.15f, 1.5f, 2.4f}, {0.05f, 0.45f, -0.8f});
    r_->renderFrame(0.0);
    expectDisplacement(before, glm::vec3(0.0f), [](glm::vec3) { return true; });
}

// --- the edge-aware denoise -----------------------------------------------------------

// denoise.frag's à-trous kernel without its geometry weights (what a depth-blind filter
// does), on the CPU.
std::vector<float> blindFilter(const std::vector<float>& in, int w, int h) {
    std::vector<float> a = in, b(in.size());
    const float k[3] = {0.25f, 0.5f, 0.25f};
    for (int step : {1, 2}) {
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                float sum = 0, weight = 0;
                for (int j = -1; j <= 1; ++j)
                    for (int i = -1; i <= 1; ++i) {
                        const int qx = x + i * step, qy = y + j * step;
                        if (qx < 0 || qy < 0 || qx >= w || qy >= h) continue;
                        sum += k[i + 1] * k[j + 1] * a[std::size_t(qy) * std::size_t(w) + std::size_t(qx)];
                        weight += k[i + 1] * k[j + 1];
                    }
                b[std::size_t(y) * std::size_t(w) + std::size_t(x)] = sum / weight;
            }
        std::swap(a, b);
    }
    return a;
}

TEST_F(Temporal, TheDenoiseKeepsDepthEdgesAndSmoothsFlatNoise) {
    // A pillar hangs 3 units in front of the broad, smooth shadow of a floor-wall crease
    // (radius 1.2): dark wall beside the pillar's bright face.
    r_->resetScene();
    r_->add(makePlane(12, 12, 2));
    r_->add(makePlane(12, 6, 2), {0, 3, -3.0f}, rotationX(90));
    r_->add(makeBox({0.5f, 3.4f, 0.5f}), {0, 2.3f, 0.0f});
    r_->camera().setPerspective(glm::radians(60.0f), 0.1f, 50.0f);
    r_->camera().lookAt({0, 1.2f, 2.5f}, {0, 0.4f, -3.0f});
    // 16 frames of 256 samples turn the noise tile through all its vectors: a clean
    // picture, so what the denoise changes there is what it smears, not noise it removes.
    auto frame = [&](int samples, bool denoise, int frames = 1) {
        r_->render({.method = AOMethod::SSAO, .samples = samples, .radius = 1.2f, .denoise = denoise, .temporal = frames > 1},
                   0.0, frames);
        return occlusion();
    };
    const std::vector<float> raw = frame(256, false, 16), denoised = frame(256, true, 16);
    const std::vector<float> noisy = frame(4, false), noisyDenoised = frame(4, true);
    const std::vector<float> depth = r_->depth().pixels;
    const FloatImage normals = r_->normals();
    const std::vector<glm::vec3> world = worldPositions(*r_);
    const int n = int(kSize);
    auto at = [&](const std::vector<float>& v, int x, int y) { return v[std::size_t(y) * kSize + std::size_t(x)]; };

    // The far side of the pillar's edges: occluded wall pixels with a pillar pixel (20%
    // nearer) within 2 pixels (the filter reaches 3). A depth-blind filter pulls the
    // pillar's occlusion into them.
    // Pixels within 2 of the floor-wall crease are left out: there the kernel is one-sided
    // (the floor's taps get no weight) and flattens the crease's peak, which is not
    // bleeding across the depth edge (measured apart below).
    const std::vector<float> blind = blindFilter(raw, n, n);
    double edgeDenoise = 0, edgeBlind = 0;
    std::size_t edges = 0;
    for (int y = 4; y < n - 4; ++y)
        for (int x = 4; x < n - 4; ++x) {
            const float d = at(depth, x, y);
            bool edge = false;
            for (int j = -2; j <= 2 && !edge; ++j)
                for (int i = -2; i <= 2 && !edge; ++i) edge = at(depth, x + i, y + j) > 0 && at(depth, x + i, y + j) < 0.8f * d;
            bool crease = false;
            for (int j = -2; j <= 2; ++j)
                for (int i = -2; i <= 2; ++i)
                    crease = crease || std::abs(normals.at(x + i, y + j, 1) - normals.at(x, y, 1)) > 0.5f;
            if (!edge || crease || at(raw, x, y) < 0.05f) continue;
            ++edges;
            edgeDenoise += std::abs(at(denoised, x, y) - at(raw, x, y));
            edgeBlind += std::abs(at(blind, x, y) - at(raw, x, y));
        }
    ASSERT_GT(edges, 60u);
    edgeDenoise /= double(edges);
    edgeBlind /= double(edges);

    // Flat noise: on the floor in the crease's shadow (a plane, occluded), the spread of
    // each pixel about its 3x3 mean.
    auto roughness = [&](const std::vector<float>& v) {
        double sum = 0;
        std::size_t count = 0;
        for (int y = 1; y < n - 1; ++y)
            for (int x = 1; x < n - 1; ++x) {
                const glm::vec3 p = world[std::size_t(y) * kSize + std::size_t(x)];
                if (std::isnan(p.x) || std::abs(p.y) > 1e-3f || p.z > -1.5f) continue;
                float mean = 0;
                for (int j = -1; j <= 1; ++j)
                    for (int i = -1; i <= 1; ++i) mean += at(v, x + i, y + j) / 9.0f;
                sum += (at(v, x, y) - mean) * (at(v, x, y) - mean);
                ++count;
            }
        EXPECT_GT(count, 100u);
        return count ? sum / double(count) : 0.0;
    };
    const double before = roughness(noisy), after = roughness(noisyDenoised);
    std::printf("[ info     ] %zu wall pixels beside the pillar: mean change denoised %.4f, depth-blind filter %.4f; "
                "flat-floor roughness %.6f -> %.6f\n",
                edges, edgeDenoise, edgeBlind, before, after);
    EXPECT_GT(edgeBlind, 0.025) << "the scene must have occlusion that a depth-blind filter smears";
    // What is left is the in-plane smoothing of the wall's own gradient.
    EXPECT_LT(edgeDenoise, 0.015);
    EXPECT_LT(edgeDenoise, 0.4 * edgeBlind);
    EXPECT_GT(before, 1e-4) << "4-sample SSAO must be noisy on the floor";
    EXPECT_LT(after, 0.25 * before);
}

} // namespace
} // namespace rtgi::test
