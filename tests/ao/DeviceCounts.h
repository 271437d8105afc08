#pragma once
// What a render device holds at one moment: its resource counts and bytes (stats()) and
// every live texture by label, size and format (liveTextures()), comparable and printable,
// so a long-running test can assert that a configuration holds the same each time.
#include <algorithm>
#include <ostream>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "render/CRenderDevice.h"
#include "render/Formats.h"

namespace rtgi::test {

struct DeviceCounts {
    render::ResourceStats stats;
    std::vector<std::string> textures;   // "label WxH format", sorted

    static DeviceCounts of(const render::CRenderDevice& device) {
        DeviceCounts c{device.stats(), {}};
        for (const render::LiveTexture& t : device.liveTextures())
            c.textures.push_back(t.label + " " + std::to_string(t.width) + "x" + std::to_string(t.height) + " " +
                                 std::string(render::toString(t.format)));
        std::sort(c.textures.begin(), c.textures.end());
        return c;
    }

    bool operator==(const DeviceCounts& o) const {
        auto key = [](const render::ResourceStats& s) {
            return std::tie(s.buffers, s.bufferBytes, s.textures, s.textureBytes, s.views, s.samplers, s.programs,
                            s.pipelines, s.timerQueries);
        };
        return key(stats) == key(o.stats) && textures == o.textures;
    }

    // One line: "buffers 12 (3456 B), textures 9 (123456 B), views 14, ..."
    std::string summary() const {
        std::ostringstream s;
        s << "buffers " << stats.buffers << " (" << stats.bufferBytes << " B), textures " << stats.textures << " ("
          << stats.textureBytes << " B), views " << stats.views << ", samplers " << stats.samplers << ", programs "
          << stats.programs << ", pipelines " << stats.pipelines << ", timer queries " << stats.timerQueries;
        return s.str();
    }
};

inline std::ostream& operator<<(std::ostream& os, const DeviceCounts& c) {
    os << c.summary() << "; live textures:";
    for (const std::string& t : c.textures) os << "\n    " << t;
    return os;
}

} // namespace rtgi::test
