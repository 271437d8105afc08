#pragma once
// A perspective or orthographic camera (thesis 4.2.2: "takes care about transformations
// of the virtual camera controlled by the user interface; its state is updated each frame").
//
// A free-walk camera: position plus yaw (about +Y) and pitch; looking down -Z at yaw 0.
//
//     CCamera cam;
//     cam.setPerspective(glm::radians(60.0f), 0.1f, 500.0f);
//     cam.lookAt({0, 2, 8}, {0, 1, 0});
//     cam.moveLocal({0, 0, -speed * dt});     // forward, frame-rate independent
//     cam.rotate(dYaw, dPitch);
//     glm::mat4 vp = cam.projection(aspect) * cam.view();
//
// Projections use OpenGL's clip space (z in [-1, 1]). Near and far are kept apart by a
// minimum ratio so a degenerate setting cannot produce an infinite or NaN matrix.
#include <glm/glm.hpp>

namespace rtgi {

class CCamera {
public:
    enum class Mode { Perspective, Ortho };

    void setPerspective(float verticalFovRadians, float nearPlane, float farPlane);
    void setOrtho(float height, float nearPlane, float farPlane);   // visible height in scene units

    void setPosition(const glm::vec3& p) { position_ = p; }
    void lookAt(const glm::vec3& eye, const glm::vec3& target);
    void setYawPitch(float yaw, float pitch);
    void rotate(float dYaw, float dPitch);       // pitch is clamped short of the poles
    void moveLocal(const glm::vec3& delta);      // x right, y up, z backward (camera axes)
    void moveWorld(const glm::vec3& delta) { position_ += delta; }

    glm::mat4 view() const;
    // The same view in double precision: multiplied with model matrices on the CPU it
    // keeps eye-space positions exact for scenes far from the origin.
    glm::dmat4 viewDouble() const;
    glm::mat4 projection(float aspect) const;

    const glm::vec3& position() const { return position_; }
    float yaw() const { return yaw_; }
    float pitch() const { return pitch_; }
    glm::vec3 forward() const;
    glm::vec3 right() const;
    Mode mode() const { return mode_; }
    float nearPlane() const { return near_; }
    float farPlane() const { return far_; }
    float verticalFov() const { return fov_; }

private:
    Mode mode_ = Mode::Perspective;
    glm::vec3 position_{0.0f};
    float yaw_ = 0.0f, pitch_ = 0.0f;
    float fov_ = 1.0471976f;   // 60 degrees
    float orthoHeight_ = 10.0f;
    float near_ = 0.1f, far_ = 1000.0f;
};

} // namespace rtgi
