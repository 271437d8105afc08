// Layers.IncludesPointDown: every include under engine/ and backends/ against the layers the
// build defines (LayerCheck.h).
//   rtgi-layers-check LAYERS.TSV SOURCE_ROOT
#include <cstdio>
#include <exception>

#include "LayerCheck.h"

int main(int argc, char** argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: rtgi-layers-check LAYERS.TSV SOURCE_ROOT\n");
        return 2;
    }
    try {
        const rtgi::test::LayerMap map = rtgi::test::LayerMap::read(argv[1]);
        const rtgi::test::LayerReport report = rtgi::test::checkLayers(map, argv[2]);
        for (const std::string& v : report.violations) std::printf("layers: %s\n", v.c_str());
        // A reader that found next to nothing has misread the tree, whatever it reports.
        if (report.files < 50 || report.projectIncludes < 100) {
            std::printf("layers: read %zu files and %zu includes between them: too few for this tree\n", report.files,
                        report.projectIncludes);
            return 1;
        }
        std::printf("layers: %zu layers, %zu files, %zu project includes: %s\n", map.layers().size(), report.files,
                    report.projectIncludes, report.violations.empty() ? "every include points down" : "FAILED");
        return report.violations.empty() ? 0 : 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "layers: %s\n", e.what());
        return 2;
    }
}
