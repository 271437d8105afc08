#include "RunRecord.h"

#include "Format.h"

namespace rtgi::tradeoff {

TestViewLimit meanTestViewLimit(const std::vector<ViewData>& views, int radiusIndex) {
    TestViewLimit out;
    for (const ViewData& v : views)
        if (!v.fit && v.radius.count(radiusIndex)) {
            out.infDb += capped(v.radius.at(radiusIndex).limitInfDb);
            out.bestDb += capped(v.radius.at(radiusIndex).bestDb());
            ++out.views;
        }
    if (out.views) out.infDb /= out.views, out.bestDb /= out.views;
    return out;
}

} // namespace rtgi::tradeoff
