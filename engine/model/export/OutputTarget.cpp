// Which output a path asks for, and what each output cannot hold of a model.
#include <algorithm>
#include <cctype>

#include "model/export/ModelExport.h"

namespace rtgi {

std::optional<OutputTarget> outputTargetFor(const std::filesystem::path& path) {
    std::string e = path.extension().string();
    std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    if (e == ".json") return OutputTarget{.format = ModelFormat::Obj, .scene = true};
    const std::optional<ModelFormat> f = formatForExtension(path);
    if (!f || !writes(*f)) return std::nullopt;
    return OutputTarget{.format = *f};
}

std::string toString(const OutputTarget& t) { return t.scene ? "json" : toString(t.format); }

std::string writtenLabels(const char* separator) {
    std::string s;
    for (const auto& f : modelFormats())
        if (writes(f.format)) s += (s.empty() ? "" : separator) + std::string(f.label);
    return s;
}

std::vector<std::string> droppedBy(const C3DModel& m, const OutputTarget& target) {
    const unsigned holds = formatInfo(target.format).holds;
    std::vector<std::string> out;
    auto list = [](const std::vector<std::string>& names) {
        std::string s;
        for (std::size_t i = 0; i < names.size(); ++i) {
            if (i) s += ", ";
            if (i == 8) { s += "... " + std::to_string(names.size() - 8) + " more"; break; }
            s += names[i];
        }
        return s;
    };
    if (!(holds & kHoldsMaterials)) {
        std::vector<std::string> names;
        for (const auto& mat : m.materials) names.push_back(mat.name.empty() ? "(unnamed)" : mat.name);
        if (!names.empty())
            out.push_back(std::to_string(names.size()) + " material" + (names.size() == 1 ? "" : "s") + " (" +
                          list(names) + ")");
    }
    if (!(holds & kHoldsTextures) && !m.textures.empty())
        out.push_back(std::to_string(m.textures.size()) + " texture reference" + (m.textures.size() == 1 ? "" : "s"));
    if (!(holds & kHoldsMeshes)) {
        std::size_t nonEmpty = 0;
        for (const auto& mesh : m.meshes) nonEmpty += mesh.indices.empty() ? 0 : 1;
        if (nonEmpty > 1)
            out.push_back("mesh grouping (" + std::to_string(nonEmpty) + " meshes merged into one)");
    }
    if (!(holds & kHoldsTexCoords)) {
        bool uv = false;
        for (const auto& v : m.vertices) if (v.uv != glm::vec2(0.0f)) { uv = true; break; }
        if (uv) out.push_back("texture coordinates");
    }
    if (!(holds & kHoldsNormals))
        out.push_back("vertex normals (" + std::string(formatInfo(target.format).label) + " keeps one normal per face)");
    if (target.scene) {
        // The scene holds one start pose (the first camera that has one) and every light.
        std::vector<std::string> names;
        bool taken = false, roll = false;
        for (const auto& c : m.cameras) {
            if (!taken && c.position != c.target) { taken = true; roll = c.roll != 0.0f; continue; }
            names.push_back(c.name.empty() ? "(unnamed)" : c.name);
        }
        if (!names.empty())
            out.push_back(std::to_string(names.size()) + " camera" + (names.size() == 1 ? "" : "s") + " (" + list(names) +
                          "; the scene holds one start pose)");
        if (roll) out.push_back("camera roll (the demo's camera stays upright)");
    } else {
        if (!(holds & kHoldsCameras) && !m.cameras.empty()) out.push_back(std::to_string(m.cameras.size()) + " camera" + (m.cameras.size() == 1 ? "" : "s"));
        if (!(holds & kHoldsLights) && !m.lights.empty()) out.push_back(std::to_string(m.lights.size()) + " light" + (m.lights.size() == 1 ? "" : "s"));
    }
    if (!(holds & kHoldsFrames) && m.keyframes && m.keyframes->frames.size() > 1)
        out.push_back(std::to_string(m.keyframes->frames.size() - 1) +
                      " animation frames after frame 0 (use --frame N or --all-frames)");
    return out;
}

} // namespace rtgi
