#pragma once
// JSON text for the tools that write it by hand (rtgi-convert --info --json, scene files):
// a string literal with quotes, backslashes and control characters escaped.
#include <string>

namespace rtgi {

std::string jsonString(const std::string& s);

} // namespace rtgi
