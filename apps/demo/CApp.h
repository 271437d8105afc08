#pragma once
// The thesis demo application (thesis 4.2.2's CApp): defines the scene by overriding
// CBasicApplication::createScene (the built-in room, or a model file), and handles the
// demo's keys.
#include "CommandLine.h"
#include "app/CBasicApplication.h"

namespace rtgi::demo {

class CApp final : public CBasicApplication {
public:
    explicit CApp(DemoOptions options) : demo_(std::move(options)) {}

protected:
    void createScene() override;
    void update(double dt) override;
    void shutdown() override;
    std::string statisticsSuffix() const override;

private:
    void loadSceneFile();
    DemoOptions demo_;
};

} // namespace rtgi::demo
