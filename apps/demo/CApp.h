#pragma once
// The thesis demo application (thesis 4.2.2's CApp): defines the scene by overriding
// CBasicApplication::createScene, and handles the demo's keys.
#include "app/CBasicApplication.h"

namespace rtgi::demo {

class CApp final : public CBasicApplication {
protected:
    void createScene() override;
    void update(double dt) override;
};

} // namespace rtgi::demo
