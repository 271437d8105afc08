#include "CApp.h"

#include "DefaultScene.h"

namespace rtgi::demo {

void CApp::createScene() { buildDefaultScene(device(), scene(), camera()); }

void CApp::update(double) {
    if (input().pressed(Key::Escape)) requestQuit();
}

} // namespace rtgi::demo
