#pragma once
// Scene description files (thesis 4.1.2: "Program loads description of the scene and
// configuration data from disk"). A JSON file lists models, lights, the camera and the
// AO settings; parseSceneFile() turns it into a plain SceneDescription that an
// application builds its scene from (rtgi-demo's CApp does). Nothing here touches the GPU.
//
//     {
//       "resources": "resources.txt",                         // optional, for CResourceManager
//       "models": [
//         {"path": "sponza/sponza.obj", "name": "sponza",
//          "translate": [0, 0, 0], "rotate": [0, 90, 0],      // euler degrees (X, Y, Z), or
//          "scale": 0.01,                                      //   {"quaternion": [w, x, y, z]};
//                                                              //   euler: X first, then Y, then Z (about fixed axes)
//          "animation": {"name": "run", "speed": 1.0}}        // MD2 only; stored, not played here
//       ],
//       "lights": [
//         {"type": "point", "colour": [1, 0.9, 0.8], "intensity": 1, "position": [0, 5, 0],
//          "range": 30, "motion": {"circle": {"centre": [0, 5, 0], "radius": 4, "speed": 0.5}}}
//       ],
//       "camera": {"eye": [0, 2, 8], "target": [0, 1, 0], "fov": 60, "near": 0.1, "far": 500,
//                  "path": [{"time": 0, "eye": [...], "target": [...]}, ...]},
//       "ao": {"method": "ssao", "samples": 16, "radius": 0.5, "blur": true, "precision": "fp16",
//              "resolution": "full", "neighbourhood": "square", "aoOnAllLight": false, ...},
//                                                              // kept as JSON: ao::readAOSection reads it
//       "ambient": 0.5
//     }
//
// or {"builtin": "default"} for a scene made in code. A model is a file in any format the
// model registry reads (model/ModelFormat.h: 3DS, OBJ, MD2, OFF, PLY, STL, OM), by extension.
//
// Relative paths resolve against the scene file's folder first, then along the data
// search path given in SceneFileOptions. Every error names the file, the JSON path of the
// offending value and what is wrong, e.g.
//     scenes/sponza.json: /models/0/path: file 'x.obj' not found (searched: scenes, /data)
// Syntax errors carry nlohmann's line and column. Unknown keys are errors too (a typo
// must not silently fall back to a default).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include <nlohmann/json.hpp>

namespace rtgi {

struct SceneTransform {
    glm::vec3 translate{0.0f};
    glm::quat rotate{1.0f, 0.0f, 0.0f, 0.0f};
    glm::vec3 scale{1.0f};
};

// An MD2 animation to play (by name, as the file's frame names: "run", "stand", ...).
// Parsed and passed through; the GPU keyframe animation reads it.
struct ModelAnimation {
    std::string name;
    float speed = 1.0f;   // playback rate; 1 = the MD2 convention of 10 frames a second
};

struct SceneModel {
    std::string name;                       // default: the file name
    std::filesystem::path path;             // resolved, existing
    SceneTransform transform;
    std::optional<ModelAnimation> animation;
    bool selectable = true;
};

struct LightCircle {
    glm::vec3 centre{0.0f};
    float radius = 1.0f;
    float speed = 1.0f;   // radians per second
};

struct SceneLight {
    std::string name;
    glm::vec3 colour{1.0f};
    float intensity = 1.0f;
    glm::vec3 position{0.0f, 5.0f, 0.0f};
    float range = 50.0f;
    std::optional<LightCircle> circle;     // motion; none: static
};

struct CameraKeyframe {
    double time = 0;
    glm::vec3 eye{0.0f}, target{0.0f, 0.0f, -1.0f};
};

struct SceneCamera {
    std::optional<glm::vec3> eye, target;   // none: the application picks a view
    float fovDegrees = 60.0f;
    std::optional<float> nearPlane, farPlane;
    std::vector<CameraKeyframe> path;       // sorted by time; linear between keys

    // The pose at time t along the path (clamped to its ends); path must not be empty.
    CameraKeyframe poseAt(double t) const;
};

struct SceneDescription {
    std::filesystem::path file;             // the scene file itself
    std::string builtin;                    // "default": the built-in scene (models may add to it)
    std::vector<SceneModel> models;
    std::vector<SceneLight> lights;
    SceneCamera camera;
    // The "ao" section as written (an object, or null when absent): the AO library reads
    // and checks it (ao::readAOSection in ao/AOOverrides.h), since the keys are its
    // techniques' parameters.
    nlohmann::json ao;
    std::optional<float> ambient;
    std::optional<std::filesystem::path> resources;   // resolved resource file
};

struct SceneFileOptions {
    std::vector<std::filesystem::path> dataPath;   // searched after the scene file's folder
};

// Throws rtgi::Error as described above.
SceneDescription parseSceneFile(const std::filesystem::path& file, const SceneFileOptions& options = {});
// The same from text in memory; `file` names it in errors and anchors relative paths.
SceneDescription parseSceneText(const std::string& text, const std::filesystem::path& file,
                                const SceneFileOptions& options = {});

} // namespace rtgi
