#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <fstream>
#include <memory>
#include <mutex>
#include <thread>

#include "TestData.h"
#include "core/Error.h"
#include "model/CLoader.h"
#include "model/LoadOptions.h"
#include "model/ModelFactory.h"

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

namespace {
// Opens when the test says so; waiting gives up after 10 s so that a broken loader fails
// the test instead of hanging it.
class Gate {
public:
    void open() {
        { std::lock_guard lock(m_); open_ = true; }
        cv_.notify_all();
    }
    bool wait() {
        std::unique_lock lock(m_);
        return cv_.wait_for(lock, std::chrono::seconds(10), [&] { return open_; });
    }

private:
    std::mutex m_;
    std::condition_variable cv_;
    bool open_ = false;
};

// Waits for `pred` (10 s at most); true when it came.
template <class Pred>
bool waitFor(Pred pred) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (!pred()) {
        if (std::chrono::steady_clock::now() > until) return false;
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    return true;
}
} // namespace

// The load starts only after cancel() was called, so the parser must see the cancel: a
// loader whose cancel() did nothing would hand back the grid instead.
TEST(Loader, Cancel) {
    auto p = bigObj();
    auto gate = std::make_shared<Gate>();
    CLoader loader([p, gate](const LoadOptions& opt) {
        if (!gate->wait()) throw Error("test gate never opened");
        return loadModel(p, opt);
    });
    loader.cancel();
    gate->open();
    try {
        C3DModel m = loader.get();
        ADD_FAILURE() << "the load finished with " << m.triangleCount() << " triangles after cancel()";
    } catch (const LoadCancelled& e) {
        EXPECT_NE(std::string(e.what()).find(p.string()), std::string::npos) << e.what();
    }
    // It stopped in the parse: the loader reports 1 only when a load completes.
    EXPECT_LT(loader.progress(), 1.0f);
}

// A load that is not cancelled is not cut short by the same path.
TEST(Loader, JobRunsToTheEndWithoutCancel) {
    auto p = bigObj();
    CLoader loader([p](const LoadOptions& opt) { return loadModel(p, opt); });
    EXPECT_EQ(loader.get().triangleCount(), 400u * 400u * 2u);
    EXPECT_FLOAT_EQ(loader.progress(), 1.0f);
}

TEST(Loader, ErrorArrivesThroughGet) {
    CLoader loader("/nonexistent/file.obj");
    EXPECT_THROW(loader.get(), Error);
}

// The destructor cancels a running load and returns only after the thread has ended:
// the job below runs on for a while after it sees the cancel, and says when it is done.
TEST(Loader, DestructorJoins) {
    struct Seen {
        std::atomic<bool> started{false}, cancelled{false}, ended{false};
    };
    auto seen = std::make_shared<Seen>();  // shared: a thread left running must not outlive it
    {
        CLoader loader([seen](const LoadOptions& opt) -> C3DModel {
            seen->started = true;
            seen->cancelled = waitFor([&] { return opt.cancel->load(); });
            std::this_thread::sleep_for(std::chrono::milliseconds(100));
            seen->ended = true;
            opt.checkCancel("job");
            return {};
        });
        ASSERT_TRUE(waitFor([&] { return seen->started.load(); })) << "the job never started";
    }
    EXPECT_TRUE(seen->cancelled) << "the destructor did not cancel the load";
    EXPECT_TRUE(seen->ended) << "the destructor returned before the load's thread ended";
}
