#pragma once
// What a scene node draws (thesis 4.2.2: "render mode, pass, shader, 3D model, FBO"):
// a mesh on the GPU, its material and which passes it takes part in. Where it is drawn is
// the caller's: the thesis's entity carried its FBO, here the renderer is handed the target
// of each view it draws (CAORenderer::render(..., target), a CFBO's views), so one entity
// can appear in several views and none holds a target nobody renders into.
#include <cstdint>
#include <memory>
#include <string>

#include <optional>

#include "model/C3DModel.h"   // rtgi::Material
#include "scene/MD2Animation.h"

namespace rtgi {

class CMesh;
class CAnimatedMesh;

namespace Pass {
// Bit flags of the passes an entity takes part in.
enum : std::uint32_t {
    Geometry = 1u << 0,     // G-buffer / forward colour
    Occluder = 1u << 1,     // counts as an occluder for AO
    Overlay = 1u << 2,      // drawn after composite (gizmos, light markers)
    Default = Geometry | Occluder,
};
} // namespace Pass

struct CEntity {
    enum class RenderMode { Perspective, Ortho };

    std::shared_ptr<CMesh> mesh;
    // A keyframed (MD2) mesh instead of `mesh`, and what it plays. Entities sharing one
    // CAnimatedMesh share its frame data and draw as one instanced draw, each with its own
    // animation, phase and transform (CBasicSceneManager::collectAnimated/drawAnimated).
    std::shared_ptr<CAnimatedMesh> animated;
    AnimationState animation;
    // Replaces every submesh's own material (built-in shapes use it to colour a mesh).
    std::optional<Material> material;
    std::uint32_t passes = Pass::Default;
    RenderMode mode = RenderMode::Perspective;
    bool selectable = true;
};

} // namespace rtgi
