#pragma once
// The built-in default scene, made in code: a room with pillars, boxes and spheres where
// ambient occlusion reads clearly, one light circling and one box orbiting, so a newcomer
// sees a dynamic scene in one command. No files needed.
#include "render/CRenderDevice.h"
#include "scene/CBasicSceneManager.h"
#include "scene/CCamera.h"

namespace rtgi::demo {

void buildDefaultScene(render::CRenderDevice& device, CBasicSceneManager& scene, CCamera& camera);

} // namespace rtgi::demo
