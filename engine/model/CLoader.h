#pragma once
// CLoader: loads a model on a background thread (thesis 4.2.2), so the application keeps
// rendering while a big scene arrives.
//
//     rtgi::CLoader loader("scenes/sponza/sponza.obj");
//     while (!loader.ready()) { drawLoadingScreen(loader.progress()); }
//     rtgi::C3DModel m = loader.get();   // rethrows the load's rtgi::Error, if any
//
// cancel() asks the parser to stop at its next check (every 64k lines or 1k chunks);
// get() then throws rtgi::LoadCancelled. The destructor cancels and joins, so a
// CLoader never outlives its thread.
//
// Any other load runs the same way when it takes the options it is handed (their
// progress and cancel are this loader's):
//
//     rtgi::CLoader loader([](const rtgi::LoadOptions& o) { return rtgi::loadModel(path, o); });
#include <atomic>
#include <filesystem>
#include <functional>
#include <future>

#include "model/C3DModel.h"
#include "model/LoadOptions.h"

namespace rtgi {

class CLoader {
public:
    // The load to run on the thread; it reports progress and honours cancel through
    // `options`, as loadModel (ModelFactory.h) does.
    using Job = std::function<C3DModel(const LoadOptions& options)>;

    // loadModel(path) on the thread.
    explicit CLoader(std::filesystem::path path);
    explicit CLoader(Job job);
    ~CLoader();
    CLoader(const CLoader&) = delete;
    CLoader& operator=(const CLoader&) = delete;

    float progress() const { return progress_.load(std::memory_order_relaxed); }
    bool ready() const;
    void cancel() { cancel_.store(true); }
    // Blocks until the load ends; call once.
    C3DModel get();

private:
    std::atomic<float> progress_{0.0f};
    std::atomic<bool> cancel_{false};
    std::future<C3DModel> result_;
};

} // namespace rtgi
