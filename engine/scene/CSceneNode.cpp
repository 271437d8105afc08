#include "scene/CSceneNode.h"

#include <glm/gtc/matrix_transform.hpp>

namespace rtgi {

CSceneNode& CSceneNode::addChild(std::string name) {
    children_.push_back(std::make_unique<CSceneNode>(std::move(name)));
    return *children_.back();
}

glm::mat4 CSceneNode::localTransform() const {
    return glm::translate(glm::mat4(1.0f), translation_) * glm::mat4_cast(rotation_) * glm::scale(glm::mat4(1.0f), scale_);
}

void CSceneNode::update(double sceneTime, const glm::mat4& parentWorld) {
    if (animator_) animator_(*this, sceneTime);
    world_ = parentWorld * localTransform();
    for (auto& c : children_) c->update(sceneTime, world_);
}

CSceneNode* CSceneNode::find(const std::string& name) {
    if (name_ == name) return this;
    for (auto& c : children_)
        if (auto* n = c->find(name)) return n;
    return nullptr;
}

} // namespace rtgi
