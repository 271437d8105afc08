// libFuzzer harness for scene description files (parseSceneText, then the "ao" section
// through ao::readAOSection, as an application reads it): any text gives a
// SceneDescription or an rtgi::Error, never a crash or another exception type (nlohmann's
// own exceptions must not escape). A description that parses holds what SceneFile.h
// promises: finite numbers, models that name existing files, camera keyframes in
// increasing time order; its AO settings are in their ranges.
//
// The scene "file" lies in a folder of this process's own with a few files in it
// (model.obj, crowd.md2, resources.txt), so relative paths can resolve.
#include <cmath>
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "FuzzSupport.h"
#include "ao/AOOverrides.h"
#include "ao/techniques/TechniqueRegistry.h"
#include "scene/SceneFile.h"

namespace {

namespace fs = std::filesystem;

class SceneFolder {
public:
    SceneFolder() : dir_(fs::temp_directory_path() / ("rtgi-fuzz-scene-" + std::to_string(::getpid()))) {
        fs::create_directories(dir_);
        for (const char* name : {"model.obj", "crowd.md2", "resources.txt"}) std::ofstream(dir_ / name) << "\n";
    }
    ~SceneFolder() {
        std::error_code ec;
        fs::remove_all(dir_, ec);
    }
    fs::path file() const { return dir_ / "fuzz.json"; }

private:
    fs::path dir_;
};

bool finite(glm::vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

void checkDescription(const rtgi::SceneDescription& d) {
    using rtgi::fuzz::check;
    check(!d.builtin.empty() || !d.models.empty(), "a scene with neither models nor builtin");
    for (const auto& m : d.models) {
        check(fs::is_regular_file(m.path), "model path '" + m.path.string() + "' is not a file");
        const auto& t = m.transform;
        check(finite(t.translate) && finite(t.scale) && std::isfinite(t.rotate.w) && std::isfinite(t.rotate.x) &&
                  std::isfinite(t.rotate.y) && std::isfinite(t.rotate.z),
              "model '" + m.name + "' has a transform that is not finite");
        if (m.animation) check(!m.animation->name.empty() && std::isfinite(m.animation->speed), "bad animation");
    }
    for (const auto& l : d.lights) {
        check(finite(l.colour) && finite(l.position) && std::isfinite(l.intensity) && std::isfinite(l.range),
              "light '" + l.name + "' has a value that is not finite");
        if (l.circle)
            check(finite(l.circle->centre) && std::isfinite(l.circle->radius) && std::isfinite(l.circle->speed),
                  "light '" + l.name + "' has a motion that is not finite");
    }
    const auto& c = d.camera;
    check(c.eye.has_value() == c.target.has_value(), "camera with eye but no target or the other way");
    if (c.eye) check(finite(*c.eye) && finite(*c.target), "camera pose is not finite");
    check(std::isfinite(c.fovDegrees) && c.fovDegrees > 0 && c.fovDegrees < 180, "camera fov out of (0, 180)");
    for (std::size_t i = 0; i < c.path.size(); ++i) {
        check(std::isfinite(c.path[i].time) && finite(c.path[i].eye) && finite(c.path[i].target),
              "camera keyframe " + std::to_string(i) + " is not finite");
        if (i) check(c.path[i].time > c.path[i - 1].time, "camera keyframes out of time order");
    }
    if (!c.path.empty()) {
        const double mid = c.path.front().time / 2 + c.path.back().time / 2;
        const auto pose = c.poseAt(mid);
        check(finite(pose.eye) && finite(pose.target), "camera pose along the path is not finite");
    }
    if (d.resources) check(fs::is_regular_file(*d.resources), "resources path is not a file");
}

void checkAO(const rtgi::ao::AOOverrides& o) {
    using rtgi::fuzz::check;
    namespace ao = rtgi::ao;
    ao::AOSettings s;
    o.applyTo(s);
    for (const auto& [key, value] : s.parameters) {
        const ao::ParameterSpec* p = ao::findParameter(key);
        check(p != nullptr, "an AO parameter no technique declares: " + key);
        check(p->kind == ao::ParameterKind::Choice ? value >= 0 && value < float(p->choiceCount())
                                                   : ao::parameterError(*p, double(value)).empty(),
              "AO parameter " + key + " accepted out of its range");
    }
    check(!o.samples || (*o.samples >= 1 && *o.samples <= 256), "AO samples out of 1..256");
    check(!o.radius || (std::isfinite(*o.radius) && *o.radius > 0), "AO radius not positive");
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    rtgi::fuzz::quietLog();
    static const SceneFolder folder;
    rtgi::SceneDescription d;
    try {
        d = rtgi::parseSceneText(rtgi::fuzz::text(data, size), folder.file());
    } catch (const rtgi::Error&) {
        return 0;
    }
    checkDescription(d);
    try {
        checkAO(rtgi::ao::readAOSection(d.ao, d.file));
    } catch (const rtgi::Error&) {
    }
    return 0;
}
