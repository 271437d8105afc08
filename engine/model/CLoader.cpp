#include "model/CLoader.h"

#include "model/ModelFactory.h"

namespace rtgi {

CLoader::CLoader(std::filesystem::path path)
    : CLoader(Job([p = std::move(path)](const LoadOptions& opt) { return loadModel(p, opt); })) {}

CLoader::CLoader(Job job) {
    result_ = std::async(std::launch::async, [this, job = std::move(job)] {
        LoadOptions opt;
        opt.progress = &progress_;
        opt.cancel = &cancel_;
        C3DModel m = job(opt);
        progress_.store(1.0f);
        return m;
    });
}

CLoader::~CLoader() {
    if (result_.valid()) {
        cancel_.store(true);
        result_.wait();
    }
}

bool CLoader::ready() const {
    return result_.valid() && result_.wait_for(std::chrono::seconds(0)) == std::future_status::ready;
}

C3DModel CLoader::get() { return result_.get(); }

} // namespace rtgi
