#pragma once
// Feeds a GLFW window's keyboard and mouse into a CInputManager.
#include <string>

struct GLFWwindow;
namespace rtgi { class CInputManager; }

namespace rtgi::gl {
void attachWindowInput(GLFWwindow* window, CInputManager& input);
void pollWindowEvents();
void setWindowTitle(GLFWwindow* window, const std::string& title);
} // namespace rtgi::gl
