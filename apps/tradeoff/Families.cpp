#include "Families.h"

namespace rtgi::tradeoff {

std::vector<Family> families(bool quick) {
    const std::vector<float> strength = quick ? std::vector<float>{0.5f, 1.0f, 2.0f}
                                              : std::vector<float>{0.0625f, 0.09f, 0.125f, 0.18f, 0.25f, 0.35f, 0.5f, 0.7f,
                                                                   1.0f, 1.4f, 2.0f, 2.8f, 4.0f, 5.6f, 8.0f};
    std::vector<Family> out;
    for (const ao::TechniqueCase& c : ao::techniqueCases()) {
        Family f{c.key, c.settings, c.tradeoffSamples, strength, c.fitted, {}};
        for (const ao::ParameterSpec* p : c.fitted) {
            const auto g = quick ? p->quickFitGrid : p->fitGrid;
            f.grids.emplace_back(g.begin(), g.end());
        }
        out.push_back(std::move(f));
    }
    return out;
}

std::vector<std::vector<float>> gridPoints(const Family& f) {
    std::vector<std::vector<float>> points{{}};
    for (const auto& grid : f.grids) {
        std::vector<std::vector<float>> next;
        for (const auto& p : points)
            for (float v : grid) {
                next.push_back(p);
                next.back().push_back(v);
            }
        points = std::move(next);
    }
    return points;
}

} // namespace rtgi::tradeoff
