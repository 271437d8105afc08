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
#include "scene/JsonReader.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace rtgi {
namespace {

class Reader : public JsonReader {
public:
    Reader(fs::path file, const SceneFileOptions& options) : JsonReader(std::move(file)), options_(options) {}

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
        if (root.contains("ao")) {
            // Read by the AO library (ao/AOOverrides.h), which knows the techniques' keys.
            if (!root["ao"].is_object()) fail("/ao", std::string("expected an object, got ") + root["ao"].type_name());
            d.ao = root["ao"];
        }
        if (root.contains("ambient")) d.ambient = numberIn(root["ambient"], "/ambient", 0, 100, false, ">= 0");
        if (root.contains("resources")) d.resources = path(root["resources"], "/resources");
        return d;
    }

private:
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
