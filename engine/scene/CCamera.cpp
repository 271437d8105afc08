#include "scene/CCamera.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace rtgi {
namespace {
constexpr float kMaxPitch = 1.5533430f;   // 89 degrees: the view basis stays defined

// Keeps a usable frustum whatever the caller asks: positive near, far beyond near.
void sanitiseRange(float& n, float& f) {
    if (!(n > 0.0f) || !std::isfinite(n)) n = 1e-4f;
    if (!std::isfinite(f) || !(f > n * 1.0001f)) f = n * 1.0001f + 1e-6f;
}
} // namespace

void CCamera::setPerspective(float fov, float n, float f) {
    mode_ = Mode::Perspective;
    fov_ = std::clamp(std::isfinite(fov) ? fov : 1.0f, 1e-3f, 3.1f);
    sanitiseRange(n, f);
    near_ = n;
    far_ = f;
}

void CCamera::setOrtho(float height, float n, float f) {
    mode_ = Mode::Ortho;
    orthoHeight_ = height > 0 && std::isfinite(height) ? height : 1.0f;
    if (!std::isfinite(n)) n = 0.0f;
    if (!std::isfinite(f) || !(f > n)) f = n + 1.0f;
    near_ = n;
    far_ = f;
}

void CCamera::lookAt(const glm::vec3& eye, const glm::vec3& target) {
    position_ = eye;
    glm::vec3 d = target - eye;
    if (glm::dot(d, d) < 1e-20f) return;
    d = glm::normalize(d);
    yaw_ = std::atan2(-d.x, -d.z);
    pitch_ = std::clamp(std::asin(std::clamp(d.y, -1.0f, 1.0f)), -kMaxPitch, kMaxPitch);
}

void CCamera::setYawPitch(float yaw, float pitch) {
    yaw_ = yaw;
    pitch_ = std::clamp(pitch, -kMaxPitch, kMaxPitch);
}

void CCamera::rotate(float dYaw, float dPitch) { setYawPitch(yaw_ + dYaw, pitch_ + dPitch); }

glm::vec3 CCamera::forward() const {
    return {-std::sin(yaw_) * std::cos(pitch_), std::sin(pitch_), -std::cos(yaw_) * std::cos(pitch_)};
}

glm::vec3 CCamera::right() const { return {std::cos(yaw_), 0.0f, -std::sin(yaw_)}; }

void CCamera::moveLocal(const glm::vec3& d) {
    const glm::vec3 up = glm::cross(right(), forward());
    position_ += right() * d.x + up * d.y - forward() * d.z;
}

glm::mat4 CCamera::view() const { return glm::lookAt(position_, position_ + forward(), glm::vec3(0, 1, 0)); }

glm::dmat4 CCamera::viewDouble() const {
    const double cy = std::cos(double(yaw_)), sy = std::sin(double(yaw_));
    const double cp = std::cos(double(pitch_)), sp = std::sin(double(pitch_));
    const glm::dvec3 f{-sy * cp, sp, -cy * cp};
    const glm::dvec3 p(position_);
    return glm::lookAt(p, p + f, glm::dvec3(0, 1, 0));
}

glm::mat4 CCamera::projection(float aspect) const {
    if (!(aspect > 0.0f) || !std::isfinite(aspect)) aspect = 1.0f;
    if (mode_ == Mode::Ortho) {
        const float h = orthoHeight_ * 0.5f, w = h * aspect;
        return glm::ortho(-w, w, -h, h, near_, far_);
    }
    return glm::perspective(fov_, aspect, near_, far_);
}

} // namespace rtgi
