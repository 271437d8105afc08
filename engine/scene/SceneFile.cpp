#include "scene/SceneFile.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <sstream>
#include <system_error>

#include <nlohmann/json.hpp>

#include "core/Error.h"
#include "model/ModelFormat.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace rtgi {
namespace {

class Reader {
public:
    Reader(fs::path file, const SceneFileOptions& options) : file_(std::move(file)), options_(options) {}

    [[noreturn]] void fail(const std::string& ptr, const std::string& what) const {
        throw Error(file_.string() + ": " + (ptr.empty() ? "/" : ptr), what);
    }

    const json& object(const json& j, const std::string& ptr, std::initializer_list<const char*> allowed) const {
        if (!j.is_object()) fail(ptr, std::string("expected an object, got ") + j.type_name());
        for (auto it = j.begin(); it != j.end(); ++it) {
            if (std::find_if(allowed.begin(), allowed.end(), [&](const char* a) { return it.key() == a; }) != allowed.end())
                continue;
            std::string list;
            for (const char* a : allowed) list += std::string(list.empty() ? "" : ", ") + a;
            fail(ptr + "/" + it.key(), "unknown key '" + it.key() + "' (expected one of: " + list + ")");
        }
        return j;
    }

    double number(const json& j, const std::string& ptr) const {
        if (!j.is_number()) fail(ptr, std::string("expected a number, got ") + j.type_name());
        double v = j.get<double>();
        if (!std::isfinite(v)) fail(ptr, "expected a finite number");
        return v;
    }
    // A number kept as a float: a finite double beyond float's range would become infinity.
    float single(const json& j, const std::string& ptr) const {
        const double v = number(j, ptr);
        if (std::fabs(v) > double(std::numeric_limits<float>::max())) fail(ptr, "out of range for a float, got " + j.dump());
        return float(v);
    }
    float numberIn(const json& j, const std::string& ptr, double lo, double hi, bool loOpen, const char* range) const {
        double v = number(j, ptr);
        if (v < lo || (loOpen && v == lo) || v > hi) fail(ptr, std::string("must be ") + range + ", got " + j.dump());
        return float(v);
    }
    int integer(const json& j, const std::string& ptr) const {
        if (!j.is_number_integer()) {
            if (j.is_number()) fail(ptr, "expected a whole number, got " + j.dump());
            fail(ptr, std::string("expected a whole number, got ") + j.type_name());
        }
        // Far outside any valid range either way; clamped so the range check reports it.
        return int(std::clamp(j.get<long long>(), -1'000'000'000LL, 1'000'000'000LL));
    }
    bool boolean(const json& j, const std::string& ptr) const {
        if (!j.is_boolean()) fail(ptr, std::string("expected true or false, got ") + j.type_name());
        return j.get<bool>();
    }
    std::string string(const json& j, const std::string& ptr) const {
        if (!j.is_string()) fail(ptr, std::string("expected a string, got ") + j.type_name());
        return j.get<std::string>();
    }
    template <class T>
    T choice(const json& j, const std::string& ptr, std::initializer_list<std::pair<const char*, T>> options) const {
        const std::string s = string(j, ptr);
        std::string list;
        for (auto& [name, value] : options) {
            if (s == name) return value;
            list += std::string(list.empty() ? "" : ", ") + name;
        }
        fail(ptr, "unknown value '" + s + "' (expected one of: " + list + ")");
    }
    glm::vec3 vec3(const json& j, const std::string& ptr) const {
        if (!j.is_array() || j.size() != 3) fail(ptr, std::string("expected an array of 3 numbers, got ") + (j.is_array() ? "an array of " + std::to_string(j.size()) : j.type_name()));
        return {single(j[0], ptr + "/0"), single(j[1], ptr + "/1"), single(j[2], ptr + "/2")};
    }

    fs::path path(const json& j, const std::string& ptr) const {
        const fs::path p = string(j, ptr);
        if (p.empty()) fail(ptr, "empty path");
        std::error_code ec;
        std::vector<fs::path> searched;
        if (p.is_absolute()) {
            if (fs::is_regular_file(p, ec)) return p;
        } else {
            searched.push_back(file_.parent_path().empty() ? fs::path(".") : file_.parent_path());
            for (const auto& d : options_.dataPath) searched.push_back(d);
            for (const auto& d : searched)
                if (fs::is_regular_file(d / p, ec)) return (d / p).lexically_normal();
        }
        std::string list;
        for (const auto& d : searched) list += (list.empty() ? "" : ", ") + d.string();
        fail(ptr, "file '" + p.string() + "' not found" + (searched.empty() ? "" : " (searched: " + list + ")"));
    }

    SceneTransform transform(const json& m, const std::string& ptr) const {
        SceneTransform t;
        if (m.contains("translate")) t.translate = vec3(m["translate"], ptr + "/translate");
        if (m.contains("rotate")) {
            const json& r = m["rotate"];
            const std::string rp = ptr + "/rotate";
            if (r.is_array()) {
                t.rotate = glm::quat(glm::radians(vec3(r, rp)));
            } else if (r.is_object()) {
                object(r, rp, {"euler", "quaternion"});
                if (r.contains("euler") == r.contains("quaternion")) fail(rp, "expected exactly one of 'euler' or 'quaternion'");
                if (r.contains("euler")) {
                    t.rotate = glm::quat(glm::radians(vec3(r["euler"], rp + "/euler")));
                } else {
                    const json& q = r["quaternion"];
                    if (!q.is_array() || q.size() != 4) fail(rp + "/quaternion", "expected an array of 4 numbers [w, x, y, z]");
                    glm::quat v(single(q[0], rp + "/quaternion/0"), single(q[1], rp + "/quaternion/1"),
                                single(q[2], rp + "/quaternion/2"), single(q[3], rp + "/quaternion/3"));
                    if (!(glm::length(v) > 1e-6f)) fail(rp + "/quaternion", "a rotation quaternion must not be zero");
                    t.rotate = glm::normalize(v);
                }
            } else {
                fail(rp, std::string("expected euler degrees [x, y, z] or {\"quaternion\": [w, x, y, z]}, got ") + r.type_name());
            }
        }
        if (m.contains("scale")) {
            const json& s = m["scale"];
            const std::string sp = ptr + "/scale";
            t.scale = s.is_array() ? vec3(s, sp) : glm::vec3(single(s, sp));
            if (t.scale.x == 0 || t.scale.y == 0 || t.scale.z == 0) fail(sp, "scale must not be zero");
        }
        return t;
    }

    SceneModel model(const json& m, const std::string& ptr) const {
        object(m, ptr, {"path", "name", "translate", "rotate", "scale", "animation", "selectable"});
        if (!m.contains("path")) fail(ptr, "a model needs a 'path'");
        SceneModel out;
        out.path = path(m["path"], ptr + "/path");
        if (!formatForExtension(out.path))
            fail(ptr + "/path", "'" + out.path.filename().string() + "' is not a model format rtgi reads (" +
                                    formatLabels() + ", by extension)");
        out.name = m.contains("name") ? string(m["name"], ptr + "/name") : out.path.filename().string();
        out.transform = transform(m, ptr);
        if (m.contains("selectable")) out.selectable = boolean(m["selectable"], ptr + "/selectable");
        if (m.contains("animation")) {
            const json& a = m["animation"];
            const std::string ap = ptr + "/animation";
            ModelAnimation anim;
            if (a.is_string()) {
                anim.name = string(a, ap);
            } else {
                object(a, ap, {"name", "speed"});
                if (!a.contains("name")) fail(ap, "an animation needs a 'name'");
                anim.name = string(a["name"], ap + "/name");
                if (a.contains("speed")) anim.speed = numberIn(a["speed"], ap + "/speed", 0, 1000, false, "0 to 1000");
            }
            if (anim.name.empty()) fail(ap, "empty animation name");
            out.animation = anim;
        }
        return out;
    }

    SceneLight light(const json& l, const std::string& ptr, std::size_t index) const {
        object(l, ptr, {"type", "name", "colour", "color", "intensity", "position", "range", "motion"});
        SceneLight out;
        out.name = "light " + std::to_string(index);
        if (l.contains("type")) choice<int>(l["type"], ptr + "/type", {{"point", 0}});
        if (l.contains("name")) out.name = string(l["name"], ptr + "/name");
        for (const char* key : {"colour", "color"})
            if (l.contains(key)) {
                out.colour = vec3(l[key], ptr + "/" + key);
                if (glm::any(glm::lessThan(out.colour, glm::vec3(0)))) fail(ptr + "/" + key, "colour components must be >= 0");
            }
        if (l.contains("intensity")) out.intensity = numberIn(l["intensity"], ptr + "/intensity", 0, 1e6, false, ">= 0");
        if (l.contains("position")) out.position = vec3(l["position"], ptr + "/position");
        if (l.contains("range")) out.range = numberIn(l["range"], ptr + "/range", 0, 1e9, true, "positive");
        if (l.contains("motion")) {
            const std::string mp = ptr + "/motion";
            const json& m = object(l["motion"], mp, {"circle"});
            if (m.contains("circle")) {
                const std::string cp = mp + "/circle";
                const json& c = object(m["circle"], cp, {"centre", "center", "radius", "speed"});
                LightCircle circle;
                circle.centre = out.position;
                for (const char* key : {"centre", "center"})
                    if (c.contains(key)) circle.centre = vec3(c[key], cp + "/" + key);
                if (c.contains("radius")) circle.radius = numberIn(c["radius"], cp + "/radius", 0, 1e9, false, ">= 0");
                if (c.contains("speed")) circle.speed = single(c["speed"], cp + "/speed");
                out.circle = circle;
            }
        }
        return out;
    }

    SceneCamera camera(const json& c, const std::string& ptr) const {
        object(c, ptr, {"eye", "target", "fov", "near", "far", "path"});
        SceneCamera out;
        if (c.contains("eye")) out.eye = vec3(c["eye"], ptr + "/eye");
        if (c.contains("target")) out.target = vec3(c["target"], ptr + "/target");
        if (out.eye.has_value() != out.target.has_value()) fail(ptr, "give both 'eye' and 'target', or neither");
        if (out.eye && glm::length(*out.eye - *out.target) <= 0) fail(ptr + "/target", "target must differ from eye");
        if (c.contains("fov")) out.fovDegrees = numberIn(c["fov"], ptr + "/fov", 0, 180, true, "in (0, 180) degrees");
        if (out.fovDegrees >= 180) fail(ptr + "/fov", "must be in (0, 180) degrees");
        if (c.contains("near")) out.nearPlane = numberIn(c["near"], ptr + "/near", 0, 1e9, true, "positive");
        if (c.contains("far")) out.farPlane = numberIn(c["far"], ptr + "/far", 0, 1e12, true, "positive");
        if (out.nearPlane && out.farPlane && *out.farPlane <= *out.nearPlane) fail(ptr + "/far", "must be greater than near");
        if (c.contains("path")) {
            const json& p = c["path"];
            const std::string pp = ptr + "/path";
            if (!p.is_array()) fail(pp, std::string("expected an array of keyframes, got ") + p.type_name());
            for (std::size_t i = 0; i < p.size(); ++i) {
                const std::string kp = pp + "/" + std::to_string(i);
                object(p[i], kp, {"time", "eye", "target"});
                for (const char* key : {"time", "eye", "target"})
                    if (!p[i].contains(key)) fail(kp, std::string("a keyframe needs '") + key + "'");
                CameraKeyframe k{.time = number(p[i]["time"], kp + "/time"), .eye = vec3(p[i]["eye"], kp + "/eye"),
                                 .target = vec3(p[i]["target"], kp + "/target")};
                if (glm::length(k.eye - k.target) <= 0) fail(kp + "/target", "target must differ from eye");
                if (!out.path.empty() && k.time <= out.path.back().time)
                    fail(kp + "/time", "keyframe times must increase");
                out.path.push_back(k);
            }
        }
        return out;
    }

    AOOverrides ao(const json& a, const std::string& ptr) const {
        object(a, ptr, {"method", "samples", "radius", "falloff", "epsilon", "strength", "bias", "blur", "precision",
                        "resolution", "neighbourhood", "neighborhood", "aoOnAllLight", "view"});
        AOOverrides o;
        using ao::AOMethod;
        if (a.contains("method"))
            o.method = choice<AOMethod>(a["method"], ptr + "/method",
                                        {{"none", AOMethod::None}, {"ssao", AOMethod::SSAO}, {"haao", AOMethod::HAAOCombined},
                                         {"haao-near", AOMethod::HAAONear}, {"haao-far", AOMethod::HAAOFar}});
        if (a.contains("samples")) {
            int s = integer(a["samples"], ptr + "/samples");
            if (s < 1 || s > 256) fail(ptr + "/samples", "must be 1 to 256, got " + a["samples"].dump());
            o.samples = s;
        }
        if (a.contains("radius")) o.radius = numberIn(a["radius"], ptr + "/radius", 0, 1e9, true, "positive");
        if (a.contains("falloff")) o.falloff = numberIn(a["falloff"], ptr + "/falloff", 0, 1e6, false, ">= 0");
        if (a.contains("epsilon")) o.epsilon = numberIn(a["epsilon"], ptr + "/epsilon", 0, 1, true, "in (0, 1]");
        if (a.contains("strength")) o.strength = numberIn(a["strength"], ptr + "/strength", 0, 1e3, false, ">= 0");
        if (a.contains("bias")) o.bias = numberIn(a["bias"], ptr + "/bias", 0, 1, false, "in [0, 1]");
        if (a.contains("blur")) o.blur = boolean(a["blur"], ptr + "/blur");
        if (a.contains("aoOnAllLight")) o.aoOnAllLight = boolean(a["aoOnAllLight"], ptr + "/aoOnAllLight");
        if (a.contains("precision"))
            o.fp32 = choice<bool>(a["precision"], ptr + "/precision", {{"fp16", false}, {"fp32", true}});
        if (a.contains("resolution"))
            o.halfResolution = choice<bool>(a["resolution"], ptr + "/resolution", {{"full", false}, {"half", true}});
        for (const char* key : {"neighbourhood", "neighborhood"})
            if (a.contains(key))
                o.neighbourhood = choice<ao::Neighbourhood>(a[key], ptr + "/" + key,
                                                            {{"square", ao::Neighbourhood::Square}, {"random", ao::Neighbourhood::Random}});
        if (a.contains("view"))
            o.view = choice<ao::DebugView>(a["view"], ptr + "/view",
                                           {{"final", ao::DebugView::Final}, {"ao", ao::DebugView::AOOnly},
                                            {"normals", ao::DebugView::Normals}, {"depth", ao::DebugView::Depth},
                                            {"albedo", ao::DebugView::Albedo}});
        return o;
    }

    SceneDescription scene(const json& root) const {
        object(root, "", {"builtin", "models", "lights", "camera", "ao", "ambient", "resources", "comment"});
        SceneDescription d;
        d.file = file_;
        if (root.contains("builtin")) d.builtin = choice<std::string>(root["builtin"], "/builtin", {{"default", "default"}});
        if (root.contains("models")) {
            const json& m = root["models"];
            if (!m.is_array()) fail("/models", std::string("expected an array of models, got ") + m.type_name());
            for (std::size_t i = 0; i < m.size(); ++i) d.models.push_back(model(m[i], "/models/" + std::to_string(i)));
        }
        if (d.builtin.empty() && d.models.empty()) fail("", "a scene needs 'models' (a non-empty array) or 'builtin'");
        if (root.contains("lights")) {
            const json& l = root["lights"];
            if (!l.is_array()) fail("/lights", std::string("expected an array of lights, got ") + l.type_name());
            for (std::size_t i = 0; i < l.size(); ++i) d.lights.push_back(light(l[i], "/lights/" + std::to_string(i), i));
        }
        if (root.contains("camera")) d.camera = camera(root["camera"], "/camera");
        if (root.contains("ao")) d.ao = ao(root["ao"], "/ao");
        if (root.contains("ambient")) d.ambient = numberIn(root["ambient"], "/ambient", 0, 100, false, ">= 0");
        if (root.contains("resources")) d.resources = path(root["resources"], "/resources");
        return d;
    }

private:
    fs::path file_;
    const SceneFileOptions& options_;
};

} // namespace

CameraKeyframe SceneCamera::poseAt(double t) const {
    if (path.empty()) return {};
    if (t <= path.front().time) return path.front();
    if (t >= path.back().time) return path.back();
    auto next = std::upper_bound(path.begin(), path.end(), t, [](double v, const CameraKeyframe& k) { return v < k.time; });
    const CameraKeyframe& a = *(next - 1);
    const CameraKeyframe& b = *next;
    const float f = float((t - a.time) / (b.time - a.time));
    return {t, glm::mix(a.eye, b.eye, f), glm::mix(a.target, b.target, f)};
}

void AOOverrides::applyTo(ao::AOSettings& s) const {
    if (method) s.method = *method;
    if (samples) s.samples = *samples;
    if (radius) s.radius = *radius;
    if (falloff) s.falloff = *falloff;
    if (epsilon) s.epsilon = *epsilon;
    if (strength) s.strength = *strength;
    if (bias) s.bias = *bias;
    if (blur) s.blur = *blur;
    if (fp32) s.fp32 = *fp32;
    if (halfResolution) s.halfResolution = *halfResolution;
    if (aoOnAllLight) s.aoOnAllLight = *aoOnAllLight;
    if (neighbourhood) s.neighbourhood = *neighbourhood;
    if (view) s.view = *view;
}

SceneDescription parseSceneText(const std::string& text, const fs::path& file, const SceneFileOptions& options) {
    json root;
    try {
        root = json::parse(text);
    } catch (const json::parse_error& e) {
        // nlohmann: "[json.exception.parse_error.101] parse error at line 3, column 5: syntax error ..."
        std::string what = e.what();
        const std::string marker = "parse error at ";
        if (auto at = what.find(marker); at != std::string::npos) what = what.substr(at + marker.size());
        throw Error(file.string(), "JSON syntax error at " + what);
    } catch (const json::exception& e) {
        // The parser's other complaints, e.g. "[json.exception.out_of_range.406] number
        // overflow parsing '1e400'": bad input too, reported as such without nlohmann's tag.
        std::string what = e.what();
        if (auto at = what.find("] "); at != std::string::npos) what = what.substr(at + 2);
        throw Error(file.string(), "JSON error: " + what);
    }
    return Reader(file, options).scene(root);
}

SceneDescription parseSceneFile(const fs::path& file, const SceneFileOptions& options) {
    std::ifstream in(file, std::ios::binary);
    std::error_code ec;
    if (!in || fs::is_directory(file, ec)) throw Error(file.string(), "cannot open scene file");
    std::ostringstream text;
    text << in.rdbuf();
    return parseSceneText(text.str(), file, options);
}

} // namespace rtgi
