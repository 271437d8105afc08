// The two levels: instances of meshes placed by the scene graph, moved and animated,
// traced where and as they are this frame.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include <glm/gtc/matrix_transform.hpp>

#include "BvhChecks.h"
#include "Md2Models.h"
#include "bvh/BvhScene.h"
#include "core/Error.h"
#include "model/CMd2Model.h"
#include "model/ModelFactory.h"
#include "scene/CSceneNode.h"
#include "scene/MD2Animation.h"
#include "scene/SceneFraming.h"

namespace rtgi::bvh::test {
namespace {

struct Mesh {
    std::vector<glm::vec3> p;
    std::vector<std::uint32_t> idx;
};

// The box [lo, hi], twelve triangles.
Mesh box(glm::vec3 lo, glm::vec3 hi) {
    Mesh m;
    for (int i = 0; i < 8; ++i) m.p.emplace_back(i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z);
    const std::uint32_t faces[6][4] = {{0, 1, 3, 2}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 3, 7, 5}};
    for (const auto& f : faces) m.idx.insert(m.idx.end(), {f[0], f[1], f[2], f[0], f[2], f[3]});
    return m;
}

// What Embree traces: every instance's triangles in world space, one after another, and
// where each instance's triangles start in that list.
struct World {
    std::vector<glm::vec3> p;
    std::vector<std::uint32_t> idx;
    std::vector<std::uint32_t> firstTriangle;
    void add(const Mesh& m, const glm::mat4& objectToWorld) {
        firstTriangle.push_back(std::uint32_t(idx.size() / 3));
        const auto base = std::uint32_t(p.size());
        for (glm::vec3 v : m.p) p.push_back(glm::vec3(objectToWorld * glm::vec4(v, 1.0f)));
        for (std::uint32_t i : m.idx) idx.push_back(base + i);
    }
    reference::ReferenceScene embree() const { return reference::ReferenceScene(floats(p), idx); }
    std::function<std::uint32_t(const BvhHit&)> idOf() const {
        return [this](const BvhHit& h) { return firstTriangle.at(h.instance) + h.triangle; };
    }
};

// The scene graph's instances: each node that names a mesh, at its world transform, in
// visiting order (parents first).
std::vector<InstanceDesc> instancesOf(const CSceneNode& root, const std::map<std::string, std::uint32_t>& meshOf) {
    std::vector<InstanceDesc> out;
    root.visit([&](const CSceneNode& n) {
        if (auto it = meshOf.find(n.name()); it != meshOf.end()) out.push_back({it->second, n.worldTransform()});
    });
    return out;
}

// Every instance in exactly one leaf of the top level, inside that leaf's box.
std::string topLevelProblem(const BvhScene& s, std::size_t instanceCount) {
    return shapeProblem(s.topNodes(), s.instances().size(), instanceCount,
                        [&](std::uint32_t slot, glm::vec3 lo, glm::vec3 hi, std::uint32_t& id) -> std::string {
                            const BvhInstance& inst = s.instances()[slot];
                            id = inst.id;
                            const glm::mat4 toWorld = glm::inverse(glm::transpose(glm::mat4(
                                inst.worldToObject[0], inst.worldToObject[1], inst.worldToObject[2], glm::vec4(0, 0, 0, 1))));
                            for (const BvhTriangle& t : s.meshView(inst.mesh).triangles)
                                for (glm::vec3 v : {t.v0, t.v1, t.v2}) {
                                    const glm::vec3 w(toWorld * glm::vec4(v, 1.0f));
                                    const glm::vec3 pad = 1e-4f * (glm::abs(w) + 1.0f);
                                    if (!holds(lo - pad, hi + pad, w)) return "box misses instance " + std::to_string(id);
                                }
                            return "";
                        });
}

TEST(BvhScene, AnEntityMovedInTheSceneGraphIsTracedAtItsNewPlace) {
    const Mesh crate = box(glm::vec3(-0.5f), glm::vec3(0.5f)), floor = box({-10, -1, -10}, {10, 0, 10});
    BvhScene scene;
    std::map<std::string, std::uint32_t> meshOf;
    meshOf["floor"] = scene.addMesh(MeshBvh::build(floor.p, floor.idx, "floor"));
    meshOf["crate"] = scene.addMesh(MeshBvh::build(crate.p, crate.idx, "crate"));
    CSceneNode root("root");
    root.addChild("floor");
    CSceneNode& holder = root.addChild("holder");
    holder.setTranslation({0, 2, 0});
    CSceneNode& node = holder.addChild("crate");
    node.setTranslation({-3, 0, 0});
    root.update(0.0);
    scene.buildTopLevel(instancesOf(root, meshOf));
    EXPECT_EQ(topLevelProblem(scene, 2), "");

    // Down through x = -3 the crate's top (y = 2.5) comes first, then the floor (y = 0).
    auto down = [&](float x) { return intersect(scene.view(), {x, 10, 0}, {0, -1, 0}, 0.0f, INFINITY); };
    ASSERT_TRUE(down(-3));
    EXPECT_NEAR(down(-3)->t, 7.5f, 1e-5f);
    EXPECT_EQ(down(-3)->instance, 1u);
    EXPECT_NEAR(down(4)->t, 10.0f, 1e-5f);

    // Moved, turned a quarter about y and scaled: same frame, new place.
    node.setTranslation({4, 1, 0});
    node.setRotation(glm::angleAxis(glm::radians(45.0f), glm::vec3(0, 1, 0)));
    node.setScale(glm::vec3(2.0f));
    root.update(1.0);
    scene.buildTopLevel(instancesOf(root, meshOf));
    EXPECT_EQ(topLevelProblem(scene, 2), "");
    EXPECT_NEAR(down(-3)->t, 10.0f, 1e-5f);
    EXPECT_EQ(down(-3)->instance, 0u);
    ASSERT_TRUE(down(4));
    EXPECT_NEAR(down(4)->t, 10.0f - 4.0f, 1e-5f);   // top at 2 + 1 + 0.5 * 2
    EXPECT_EQ(down(4)->instance, 1u);
    // A corner of the turned crate sticks out to x = 4 + sqrt(2), where the unturned one ended at 5.
    EXPECT_TRUE(occluded(scene.view(), {5.3f, 10, 0}, {0, -1, 0}, 0.0f, 6.5f));

    World world;
    world.add(floor, root.find("floor")->worldTransform());
    world.add(crate, node.worldTransform());
    const reference::ReferenceScene embree = world.embree();
    const Agreement a = compare(scene.view(), embree, randomRays({-8, -0.5f, -8}, {8, 6, 8}, 10000, 11), {}, world.idOf());
    EXPECT_GT(a.hits, a.rays / 5) << a;
    EXPECT_EQ(a.occludedDiffer, 0u) << a;
    EXPECT_EQ(a.hitMissDiffer, 0u) << a;
    EXPECT_EQ(a.tDiffer, 0u) << a;
}

TEST(BvhScene, ManyInstancesOfOneMeshAgreeWithEmbree) {
    const Mesh crate = box(glm::vec3(-0.4f), glm::vec3(0.4f));
    BvhScene scene;
    const std::uint32_t mesh = scene.addMesh(MeshBvh::build(crate.p, crate.idx, "crate"));
    std::vector<InstanceDesc> instances;
    World world;
    for (int i = 0; i < 64; ++i) {
        glm::mat4 m = glm::translate(glm::mat4(1.0f), glm::vec3(float(i % 8) - 3.5f, float(i / 8) - 3.5f, 0.3f * float(i % 5)));
        m = glm::rotate(m, 0.37f * float(i), glm::normalize(glm::vec3(1, 2, 3)));
        m = glm::scale(m, glm::vec3(0.5f + 0.02f * float(i), 1.0f, 0.8f));
        instances.push_back({mesh, m});
        world.add(crate, m);
    }
    scene.buildTopLevel(instances);
    EXPECT_EQ(topLevelProblem(scene, 64), "");
    const reference::ReferenceScene embree = world.embree();
    const Agreement a = compare(scene.view(), embree, randomRays(glm::vec3(-5.0f), glm::vec3(5.0f), 20000, 12), {}, world.idOf());
    EXPECT_GT(a.hits, a.rays / 10) << a;
    EXPECT_EQ(a.occludedDiffer, 0u) << a;
    EXPECT_EQ(a.hitMissDiffer, 0u) << a;
    EXPECT_EQ(a.tDiffer, 0u) << a;
}

TEST(BvhScene, AnMd2InstanceIsTracedAtItsCurrentFrame) {
    RTGI_REQUIRE_MD2_FILE(path, "sydney.md2");
    const C3DModel model = loadModel(path);
    ASSERT_TRUE(model.keyframes);
    const RenderArrays arrays = model.renderArrays();
    Mesh pose;
    std::vector<glm::vec3> normals;
    interpolateMd2(*model.keyframes, 0, 0, 0.0f, pose.p, normals);
    pose.idx = arrays.indices;
    ASSERT_EQ(pose.p.size(), arrays.vertices.size());

    BvhScene scene;
    const std::uint32_t mesh = scene.addMesh(MeshBvh::build(pose.p, pose.idx, "sydney.md2"));
    CSceneNode root("root");
    CSceneNode& node = root.addChild("sydney");
    node.setRotation(zUpToYUp());
    node.setScale(glm::vec3(0.04f));
    node.setTranslation({1, 0.97f, 2});
    root.update(0.0);
    const AnimationState run = playMd2Animation(model.animations, "run", "sydney.md2", {.fps = 10});

    std::size_t differFromPose = 0;
    for (double time : {0.05, 0.33, 0.71}) {
        const AnimationSample s = run.sample(time);
        Mesh now{{}, pose.idx};
        interpolateMd2(*model.keyframes, s.frameA, s.frameB, s.blend, now.p, normals);
        scene.refitMesh(mesh, now.p, now.idx);
        scene.buildTopLevel(std::vector<InstanceDesc>{{mesh, node.worldTransform()}});
        ASSERT_EQ(treeProblem(scene.meshView(mesh), pose.idx.size() / 3), "") << "time " << time;
        ASSERT_EQ(topLevelProblem(scene, 1), "");

        World world, still;
        world.add(now, node.worldTransform());
        still.add(pose, node.worldTransform());
        const reference::ReferenceScene embree = world.embree(), embreePose = still.embree();
        Box b{glm::vec3(INFINITY), glm::vec3(-INFINITY)};
        for (glm::vec3 v : world.p) b.min = glm::min(b.min, v), b.max = glm::max(b.max, v);
        const std::vector<Ray> rays = randomRays(b.min, b.max, 10000, std::uint32_t(time * 100));
        const Agreement a = compare(scene.view(), embree, rays, {}, world.idOf());
        EXPECT_GT(a.hits, a.rays / 10) << a;
        EXPECT_EQ(a.occludedDiffer, 0u) << a << " at time " << time;
        EXPECT_EQ(a.hitMissDiffer, 0u) << a << " at time " << time;
        EXPECT_EQ(a.tDiffer, 0u) << a << " at time " << time;
        for (const Ray& r : rays) differFromPose += embreePose.occluded(r.origin, r.dir, r.tnear, r.tfar) != embree.occluded(r.origin, r.dir, r.tnear, r.tfar);
    }
    // The frames played are not the build pose: the agreement above saw the animation.
    EXPECT_GT(differFromPose, 300u);
}

TEST(BvhScene, BadInstancesAreRefusedNamingTheInstance) {
    const Mesh crate = box(glm::vec3(-1.0f), glm::vec3(1.0f));
    BvhScene scene;
    const std::uint32_t mesh = scene.addMesh(MeshBvh::build(crate.p, crate.idx, "crate"));
    const std::uint32_t empty = scene.addMesh(MeshBvh::build({}, {}, "empty"));
    scene.buildTopLevel(std::vector<InstanceDesc>{{mesh, glm::mat4(1.0f)}});
    const std::vector<BvhInstance> before = scene.instances();
    auto refused = [&](std::vector<InstanceDesc> list, const std::string& says) {
        try {
            scene.buildTopLevel(list);
            ADD_FAILURE() << "accepted: " << says;
        } catch (const Error& e) {
            EXPECT_NE(std::string(e.what()).find("instance 1"), std::string::npos) << e.what();
            EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
        }
        EXPECT_EQ(scene.instances().size(), before.size());
    };
    refused({{mesh, glm::mat4(1.0f)}, {mesh, glm::scale(glm::mat4(1.0f), glm::vec3(1, 0, 1))}}, "not invertible");
    glm::mat4 nan(1.0f);
    nan[3][1] = std::nanf("");
    refused({{mesh, glm::mat4(1.0f)}, {mesh, nan}}, "non-finite");
    refused({{mesh, glm::mat4(1.0f)}, {9, glm::mat4(1.0f)}}, "names mesh 9");

    // An instance of a mesh with no triangles is left out; no instance at all hits nothing.
    scene.buildTopLevel(std::vector<InstanceDesc>{{empty, glm::mat4(1.0f)}, {mesh, glm::mat4(1.0f)}});
    ASSERT_EQ(scene.instances().size(), 1u);
    EXPECT_EQ(scene.instances()[0].id, 1u);
    EXPECT_TRUE(occluded(scene.view(), {0, 0, -5}, {0, 0, 1}, 0.0f, INFINITY));
    scene.buildTopLevel({});
    EXPECT_EQ(topLevelProblem(scene, 0), "");
    EXPECT_FALSE(occluded(scene.view(), {0, 0, -5}, {0, 0, 1}, 0.0f, INFINITY));
    EXPECT_FALSE(intersect(scene.view(), {0, 0, -5}, {0, 0, 1}, 0.0f, INFINITY));
}

} // namespace
} // namespace rtgi::bvh::test
