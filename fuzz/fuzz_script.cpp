// libFuzzer harness for recorded input scripts (CInputScript::parse): any text gives a
// script or an rtgi::Error naming the line. A script that parses has its events in frame
// order and replays into a CInputManager, every event frame in turn, with the cursor and its motion
// finite all along.
#include <cmath>
#include <optional>

#include "FuzzSupport.h"
#include "app/CInputScript.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    rtgi::fuzz::quietLog();
    std::optional<rtgi::CInputScript> script;
    try {
        script.emplace(rtgi::CInputScript::parse(rtgi::fuzz::text(data, size), "fuzz.script"));
    } catch (const rtgi::Error&) {
        return 0;
    }
    const auto& events = script->events();
    for (std::size_t i = 0; i < events.size(); ++i) {
        const auto& e = events[i];
        if (i) rtgi::fuzz::check(events[i - 1].frame <= e.frame, "events out of frame order");
        rtgi::fuzz::check(e.line >= 1, "an event without its line number");
        if (e.type == rtgi::InputEvent::Type::Key) rtgi::fuzz::check(e.key != rtgi::Key::Unknown, "an event for no key");
        if (e.type == rtgi::InputEvent::Type::Mouse)
            rtgi::fuzz::check(std::isfinite(e.dx) && std::isfinite(e.dy), "a mouse motion that is not finite");
        if (e.type == rtgi::InputEvent::Type::Screenshot) rtgi::fuzz::check(!e.file.empty(), "a screenshot without a file");
    }
    rtgi::CInputManager input;
    std::size_t shots = 0;
    for (std::size_t i = 0; i < events.size(); ++i) {
        if (i + 1 < events.size() && events[i + 1].frame == events[i].frame) continue;
        shots += script->apply(events[i].frame, input).size();
        input.beginFrame();
        rtgi::fuzz::check(std::isfinite(input.mouseX()) && std::isfinite(input.mouseY()) &&
                              std::isfinite(input.mouseDeltaX()) && std::isfinite(input.mouseDeltaY()),
                          "replayed mouse position or motion is not finite");
    }
    std::size_t expected = 0;
    for (const auto& e : events) expected += e.type == rtgi::InputEvent::Type::Screenshot;
    rtgi::fuzz::check(shots == expected, "replay returned " + std::to_string(shots) + " screenshots, the script asks for " +
                                              std::to_string(expected));
    return 0;
}
