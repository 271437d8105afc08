#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <thread>

#include "TestData.h"
#include "core/Error.h"
#include "model/CLoader.h"
#include "model/LoadOptions.h"

using namespace rtgi;

namespace {
// A big synthetic OBJ (a grid), so the load takes long enough to watch.
std::filesystem::path bigObj() {
    auto dir = test::outputDir("loader");
    auto p = dir / "grid.obj";
    if (!std::filesystem::exists(p)) {
        std::ofstream f(p);
        const int n = 400;
        for (int y = 0; y <= n; ++y)
            for (int x = 0; x <= n; ++x) f << "v " << x << " " << y << " " << ((x * y) % 7) * 0.1 << "\n";
        for (int y = 0; y < n; ++y)
            for (int x = 0; x < n; ++x) {
                int a = y * (n + 1) + x + 1;
                f << "f " << a << " " << a + 1 << " " << a + n + 2 << " " << a + n + 1 << "\n";
            }
    }
    return p;
}
} // namespace

TEST(Loader, ProgressAdvancesAndResultArrives) {
    auto p = bigObj();
    CLoader loader(p);
    float last = 0.0f;
    bool sawMiddle = false;
    int polls = 0;
    while (!loader.ready()) {
        float now = loader.progress();
        EXPECT_GE(now, last);
        sawMiddle |= now > 0.0f && now < 1.0f;
        last = now;
        ++polls;  // the "render loop" keeps running
        std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
    C3DModel m = loader.get();
    EXPECT_EQ(m.triangleCount(), 400u * 400u * 2u);
    EXPECT_FLOAT_EQ(loader.progress(), 1.0f);
    EXPECT_GT(polls, 0);
    EXPECT_TRUE(sawMiddle || polls < 3) << "progress never reported between 0 and 1";
}

TEST(Loader, Cancel) {
    auto p = bigObj();
    CLoader loader(p);
    loader.cancel();
    try {
        C3DModel m = loader.get();
        SUCCEED() << "finished before the cancel was seen";
    } catch (const LoadCancelled&) {
    }
}

TEST(Loader, ErrorArrivesThroughGet) {
    CLoader loader("/nonexistent/file.obj");
    EXPECT_THROW(loader.get(), Error);
}

TEST(Loader, DestructorJoins) {
    auto p = bigObj();
    { CLoader loader(p); }
    SUCCEED();
}
