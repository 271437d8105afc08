#pragma once
// A technique's own parameter, described once: the scene-file key and command-line option,
// its range and default, its hot keys and step, its help line. Scene files, rtgi-demo's
// command line, hot keys and overlay, AOSettings::sanitised() and rtgi-tradeoff's fit all
// read these rows instead of naming the parameter.
//
//     constexpr ParameterSpec kFalloff{.key = "falloff", .help = "SSAO falloff k ...", .defaultValue = 1,
//                                      .lo = 0, .hi = 1e6, .rangeText = ">= 0", .up = Key::Period, ...};
//
// Every value is held as a float: an integer parameter a whole number, a choice the index
// of its value name.
#include <array>
#include <cstdint>
#include <span>
#include <string_view>

#include "core/CInputManager.h"

namespace rtgi::ao {

enum class ParameterKind : std::uint8_t { Number, Integer, Choice };

struct ParameterSpec {
    std::string_view key;             // scene-file key, --key, overlay name; unique over all techniques
    std::string_view help;            // one line for --help
    ParameterKind kind = ParameterKind::Number;
    float defaultValue = 0;
    // What scene files and the command line accept: [lo, hi], or (lo, hi] with loOpen;
    // rangeText says it in errors ("must be " + rangeText).
    float lo = 0, hi = 0;
    bool loOpen = false;
    std::string_view rangeText;
    float clampLo = 0;                // sanitised() clamps to [clampLo, hi]; NaN or Inf become the default
    std::array<std::string_view, 4> choices{};   // Choice: the value names (value = index)
    std::string_view alias;           // another spelling of the key in scene files
    // Hot keys (Key::Unknown: none). A number: up multiplies by step (starting from fromZero
    // at 0, at most hi), down divides (a value below snapBelow drops to clampLo). A choice:
    // up cycles through its values.
    Key up = Key::Unknown, down = Key::Unknown;
    float step = 1.25f, fromZero = 0, snapBelow = 0;
    bool rebuilds = false;            // a change rebuilds the frame graph (target sizes depend on it)
    std::uint8_t variants = 0xff;     // bit v: the module's variant v reads it
    // rtgi-tradeoff's grid search over it (empty: held at its default).
    std::span<const float> fitGrid, quickFitGrid;

    int choiceCount() const {
        int n = 0;
        while (n < int(choices.size()) && !choices[std::size_t(n)].empty()) ++n;
        return n;
    }
    bool readBy(int variant) const { return (variants >> variant) & 1u; }
};

} // namespace rtgi::ao
