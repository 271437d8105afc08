#include "DefaultScene.h"

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "scene/CMesh.h"
#include "scene/MeshData.h"

namespace rtgi::demo {
namespace {

Material colored(const char* name, glm::vec3 diffuse, float shininess = 24.0f) {
    Material m;
    m.name = name;
    m.diffuse = diffuse;
    m.specular = glm::vec3(0.15f);
    m.shininess = shininess;
    return m;
}

} // namespace

void buildDefaultScene(render::CRenderDevice& device, CBasicSceneManager& scene, CCamera& camera) {
    // The room: a floor and three walls (open towards the camera), as one mesh.
    MeshData room;
    room.append(makePlane(16, 16, 8));
    room.append(makeBox({16, 6, 0.3f}), glm::translate(glm::mat4(1), {0, 3, -8}));
    room.append(makeBox({0.3f, 6, 16}), glm::translate(glm::mat4(1), {-8, 3, 0}));
    room.append(makeBox({0.3f, 6, 16}), glm::translate(glm::mat4(1), {8, 3, 0}));
    auto roomMesh = CMesh::create(device, room, "room");
    scene.root().addChild("room").addEntity(
        {.mesh = roomMesh, .material = colored("plaster", {0.85f, 0.82f, 0.78f}), .selectable = false});

    auto pillar = CMesh::create(device, makeCylinder(0.45f, 6, 32), "pillar");
    for (int i = 0; i < 4; ++i) {
        auto& n = scene.root().addChild("pillar" + std::to_string(i));
        n.setTranslation({-5.0f + 3.3f * float(i), 0, -7.05f});   // 0.35 from the back wall: a crease each
        n.addEntity({.mesh = pillar, .material = colored("stone", {0.75f, 0.72f, 0.68f})});
    }

    auto box = CMesh::create(device, makeBox({1, 1, 1}), "box");
    // Placed for the occlusion they show: the small box against the big one (a crease), the
    // wide one on the floor, the green one in the room's corner (three faces meeting).
    const glm::vec3 boxes[][2] = {{{-3, 0.75f, -1}, {1.5f, 1.5f, 1.5f}}, {{-1.85f, 0.4f, -0.55f}, {0.8f, 0.8f, 0.8f}},
                                  {{2.5f, 1, -2}, {2, 2, 1}}, {{7.25f, 0.6f, -7.25f}, {1.2f, 1.2f, 1.2f}}};
    const glm::vec3 boxColors[] = {{0.8f, 0.3f, 0.25f}, {0.9f, 0.75f, 0.3f}, {0.3f, 0.5f, 0.8f}, {0.4f, 0.7f, 0.4f}};
    for (int i = 0; i < 4; ++i) {
        auto& n = scene.root().addChild("box" + std::to_string(i));
        n.setTranslation(boxes[i][0]);
        n.setScale(boxes[i][1]);
        n.addEntity({.mesh = box, .material = colored("painted", boxColors[i])});
    }

    // A bench: a slab on two blocks, dark underneath.
    MeshData bench;
    bench.append(makeBox({3.2f, 0.15f, 1.1f}), glm::translate(glm::mat4(1), {0, 0.75f, 0}));
    for (float x : {-1.3f, 1.3f}) bench.append(makeBox({0.3f, 0.675f, 1.0f}), glm::translate(glm::mat4(1), {x, 0.3375f, 0}));
    auto& benchNode = scene.root().addChild("bench");
    benchNode.setTranslation({-4.0f, 0, 1.2f});
    benchNode.setRotation(glm::angleAxis(0.3f, glm::vec3(0, 1, 0)));
    benchNode.addEntity({.mesh = CMesh::create(device, bench, "bench"), .material = colored("wood", {0.55f, 0.4f, 0.28f})});

    auto sphere = CMesh::create(device, makeSphere(1, 48, 24), "sphere");
    auto& s1 = scene.root().addChild("sphere");
    s1.setTranslation({0.5f, 0.8f, 1.5f});
    s1.setScale(glm::vec3(0.8f));
    s1.addEntity({.mesh = sphere, .material = colored("ceramic", {0.9f, 0.9f, 0.92f}, 64)});

    // The moving object: a box orbiting the sphere, close to the floor so its contact
    // shadow and occlusion move with it.
    auto& orbiter = scene.root().addChild("orbiter");
    orbiter.setScale(glm::vec3(0.7f));
    orbiter.addEntity({.mesh = box, .material = colored("orbiter", {0.6f, 0.35f, 0.75f})});
    orbiter.setAnimator([](CSceneNode& n, double t) {
        const float a = float(t) * 0.8f;
        n.setTranslation({0.5f + 2.4f * std::cos(a), 0.36f, 1.5f + 2.4f * std::sin(a)});
        n.setRotation(glm::angleAxis(a * 1.5f, glm::vec3(0, 1, 0)));
    });

    scene.lights().push_back({.name = "key", .position = {3, 5, 4}, .color = {1.0f, 0.95f, 0.85f}, .intensity = 0.6f, .range = 30});
    CLight moving{.name = "moving", .position = {0, 3, 0}, .color = {0.55f, 0.65f, 1.0f}, .intensity = 0.8f, .range = 14};
    moving.animator = [](CLight& l, double t) {
        const float a = float(t) * 0.6f;
        l.position = {4.5f * std::cos(a), 2.5f, 4.5f * std::sin(a) - 1.0f};
    };
    scene.lights().push_back(moving);
    // Ambient light is what AO darkens: enough of it that the occlusion reads in the final frame.
    scene.ambientStrength = 0.75f;

    // Close enough that the contact shadows and creases are pixels wide, the corner in view.
    camera.lookAt({0.5f, 2.8f, 6.8f}, {-0.6f, 0.6f, -2.5f});
}

} // namespace rtgi::demo
