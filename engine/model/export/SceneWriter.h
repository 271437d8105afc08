#pragma once
// A scene file for rtgi-demo (engine/scene/SceneFile.h) from a converted model: the model
// entry naming the OBJ written beside it, and what OBJ cannot hold of a 3DS file: its
// first camera as the scene's start pose and its lights as point lights.
//
//     rtgi::SceneJsonOptions o;
//     o.modelPath = "sibenik.obj";         // as the JSON names it: beside the JSON
//     o.modelName = "sibenik";
//     rtgi::writeSceneJson(m, o, out.add("out/sibenik.json"));
//
// The demo's world is Y-up. A model whose up axis is Z (modelZUp) gets "rotate":
// [-90, 0, 0] (the rotation changeUpAxis(Z, Y) makes: (x, y, z) -> (x, z, -y)), and its
// camera and lights are mapped by the same rotation into the world, exactly (a swap and a
// sign). rtgi-convert brings models to Y-up for JSON unless told --up z, so the usual
// entry has no rotate at all.
//
// Camera: eye = the camera's position, target = its target (a camera whose target equals
// its position has no direction and is skipped). "fov" is vertical, as the demo's is:
// 2 atan(12 mm / lens), the lens on the 36 x 24 mm frame 3DS lenses are stated for (a
// 43.456 mm lens: 45 degrees across the 36 mm, 30.8 degrees up the 24 mm). Roll is
// dropped: the demo's camera stays upright. Near and far are left to the demo.
// Lights: "type": "point", the light's name and colour (negatives clamped to 0),
// intensity 1, and a range of the model's bounding-box diagonal (3DS lights have no
// range; the diagonal reaches the whole model). No cameras: no "camera" (the demo frames
// the model); no lights: no "lights" (the demo adds its default lights).
//
// Written by nlohmann-json, two-space indented. Numbers are the shortest text that reads
// back, as a double narrowed to float (the scene parser's way), to the same float.
#include <filesystem>
#include <string>

#include "model/C3DModel.h"

namespace rtgi {

struct SceneJsonOptions {
    std::string modelPath;   // the model entry's "path", relative to the JSON's folder
    std::string modelName;   // the model entry's "name"
    bool modelZUp = false;   // see above
};

// Vertical field of view in degrees for a 3DS lens of `lensMm` (> 0).
float verticalFovFromLens(float lensMm);

// The scene file's text (ends with a newline).
std::string sceneJson(const C3DModel& m, const SceneJsonOptions& options);
// Writes sceneJson to `path` (callers pass an AtomicOutput temporary); rtgi::Error on an
// I/O error.
void writeSceneJson(const C3DModel& m, const SceneJsonOptions& options, const std::filesystem::path& path);

} // namespace rtgi
