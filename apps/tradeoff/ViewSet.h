#pragma once
// rtgi-tradeoff's camera views (apps/tradeoff/views.json) and their split into fitting
// views, on which every method's free parameters are fitted, and test views, on which
// every table is reported:
//
//     ViewSet set = loadViewSet("apps/tradeoff/views.json");
//     for (const SceneDef& s : set.scenes)
//         for (const SceneDef::View& v : s.views) v.fit ? fitOn(v) : reportOn(v);
//
// Each view says "use": "fit" or "test". Errors name the file and the place.
#include <filesystem>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace rtgi::tradeoff {

struct SceneDef {
    std::string name, file;
    float fov = 60;
    float rotateX = 0;   // degrees about +x applied to the model (z-up files)
    struct View {
        glm::vec3 eye, target;
        bool fit = false;   // a fitting view (else a test view)
    };
    std::vector<View> views;
};

struct ViewSet {
    std::vector<float> radiusFractions;   // AO radii as fractions of each scene's diagonal
    std::string splitReason;              // why these views fit and those test (the file's words)
    std::vector<SceneDef> scenes;
};

ViewSet loadViewSet(const std::filesystem::path& file);

} // namespace rtgi::tradeoff
