#pragma once
// What a camera can see, for culling draws before they reach the rasterizer.
//
//     const Frustum frustum = Frustum::of(camera, viewport.aspect());
//     const Frustum::Planes planes = frustum.planesFor(item.world);   // once per item
//     if (Frustum::outside(planes, submesh.bounds)) continue;         // no triangle can show
//
// A frustum is the camera's clip-from-world matrix (perspective or orthographic: the same
// six clip planes -w <= x, y, z <= w). planesFor() multiplies it by an item's world
// transform in double precision and takes the six planes of the product, so they are in
// the item's model space: a model-space box is then tested corner-exactly, whatever
// rotation, scale (non-uniform, mirrored) or translation the item has. No world-space box
// is ever made, so nothing is lost to re-boxing a rotated box.
//
// outside() is conservative: true only when the whole box lies beyond one plane, so every
// triangle inside it is clipped away by the rasterizer anyway and skipping its draw never
// changes a pixel. A box crossing a plane, or crossing the camera's plane (behind and in
// front at once), counts as visible; an empty or non-finite box too.
#include <array>

#include <glm/glm.hpp>

#include "model/C3DModel.h"   // rtgi::Bounds

namespace rtgi {

class CCamera;

class Frustum {
public:
    // Plane i keeps the points p with dot(plane, (p, 1)) >= 0.
    using Planes = std::array<glm::dvec4, 6>;

    explicit Frustum(const glm::dmat4& clipFromWorld) : clipFromWorld_(clipFromWorld) {}
    // The camera's view and projection at this aspect ratio (as CAORenderer draws them).
    static Frustum of(const CCamera& camera, float aspect);

    Planes planesFor(const glm::mat4& world) const;
    static bool outside(const Planes& planes, const Bounds& box);
    // The least value of dot(plane, (p, 1)) over the box: with planes from planesFor(),
    // comparable between items (it is the clip-space value, whatever the transform).
    static double nearestDistance(const glm::dvec4& plane, const Bounds& box);

    const glm::dmat4& clipFromWorld() const { return clipFromWorld_; }

private:
    glm::dmat4 clipFromWorld_;
};

} // namespace rtgi
