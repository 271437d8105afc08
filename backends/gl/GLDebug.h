#pragma once
// Routes KHR_debug messages into the engine log: errors as errors, performance and
// portability notes as debug lines. Installed once per context when the context was
// created with the debug flag and the driver offers KHR_debug (Mesa does).
namespace rtgi::gl {
// Returns false when the context has no KHR_debug.
bool installDebugMessages();
} // namespace rtgi::gl
