#pragma once
// A node of the scene graph (thesis 4.2.2): children, a transform relative to the parent,
// and the entities drawn with it. Nodes own their children.
//
//     CSceneNode& pillar = root.addChild("pillar");
//     pillar.setTranslation({2, 0, 0});
//     pillar.addEntity(CEntity{.mesh = cylinder, .material = stone});
//     pillar.setAnimator([](CSceneNode& n, double t) { n.setRotation(...); });   // moves every frame
//     root.update(time);                       // runs animators, recomputes world transforms
//
// An animator is a function of scene time, so a headless run (fixed time step) puts
// every node at the same place on the same frame every time.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "scene/CEntity.h"

namespace rtgi {

class CSceneNode {
public:
    using Animator = std::function<void(CSceneNode&, double sceneTime)>;

    explicit CSceneNode(std::string name = {}) : name_(std::move(name)) {}

    CSceneNode& addChild(std::string name);
    void addEntity(CEntity entity) { entities_.push_back(std::move(entity)); }
    void setAnimator(Animator a) { animator_ = std::move(a); }

    void setTranslation(const glm::vec3& t) { translation_ = t; }
    void setRotation(const glm::quat& r) { rotation_ = r; }
    void setScale(const glm::vec3& s) { scale_ = s; }
    const glm::vec3& translation() const { return translation_; }
    const glm::quat& rotation() const { return rotation_; }
    const glm::vec3& scale() const { return scale_; }
    glm::mat4 localTransform() const;
    const glm::mat4& worldTransform() const { return world_; }

    // Runs animators and recomputes world transforms of this subtree.
    void update(double sceneTime, const glm::mat4& parentWorld = glm::mat4(1.0f));

    const std::string& name() const { return name_; }
    std::vector<CEntity>& entities() { return entities_; }
    const std::vector<CEntity>& entities() const { return entities_; }
    const std::vector<std::unique_ptr<CSceneNode>>& children() const { return children_; }
    CSceneNode* find(const std::string& name);

    // Visits every node depth-first, parents before children.
    template <class F>
    void visit(F&& f) const {
        f(*this);
        for (const auto& c : children_) c->visit(f);
    }

private:
    std::string name_;
    glm::vec3 translation_{0.0f};
    glm::quat rotation_{1.0f, 0.0f, 0.0f, 0.0f};
    glm::vec3 scale_{1.0f};
    glm::mat4 world_{1.0f};
    std::vector<CEntity> entities_;
    std::vector<std::unique_ptr<CSceneNode>> children_;
    Animator animator_;
};

} // namespace rtgi
