#include "frames/PassTable.h"

#include <algorithm>
#include <sstream>

#include "core/Numbers.h"

namespace rtgi::bench {
namespace {

std::string ms(const Quartiles& q) {
    return formatNumber("%.2f", q.median) + formatNumber(" (%.2f", q.q1) + formatNumber("–%.2f)", q.q3);
}
std::string was(double now, double before) {
    if (!(before > 0)) return " ← was —";
    return formatNumber(" ← was %.2f", before) + formatNumber(", %.2fx", now / before);
}
double gpuSum(const PassCell& c) {
    double sum = 0;
    for (const auto& [name, q] : c.passes) sum += q.median;
    return sum;
}
double fetchRatio(const PassCell& c) {
    const Quartiles* ssao = c.pass("ssao");
    return ssao && c.fetch.median > 0 ? ssao->median / c.fetch.median : 0.0;
}

} // namespace

double passMedian(const PassCell& cell, const std::string& part) {
    double sum = 0;
    for (const auto& [name, q] : cell.passes)
        if (name.find(part) != std::string::npos) sum += q.median;
    return sum;
}

std::string passTable(const PassRecord& now, const std::string& table, const PassRecord* before) {
    // Columns: this run's passes in order, then any the earlier run alone had.
    std::vector<std::string> columns;
    // A pass first seen in a later cell goes right after the pass before it there
    // (blur.h after ssao), so the columns keep the renderer's order.
    auto addColumns = [&](const PassRecord& r) {
        for (const PassCell& c : r.cells) {
            if (c.table != table) continue;
            auto at = columns.begin();
            for (const auto& [name, q] : c.passes) {
                auto it = std::find(columns.begin(), columns.end(), name);
                if (it == columns.end()) it = columns.insert(at, name);
                at = it + 1;
            }
        }
    };
    addColumns(now);
    if (before) addColumns(*before);

    std::ostringstream md;
    md << "| scene | config |";
    for (const auto& c : columns) md << " " << c << " |";
    md << " GPU sum | frame | fetch | ssao / fetch |\n| --- | --- |";
    for (std::size_t i = 0; i < columns.size() + 4; ++i) md << " --- |";
    md << "\n";
    for (const PassCell& c : now.cells) {
        if (c.table != table) continue;
        const PassCell* b = before ? before->find(c.table, c.scene, c.config) : nullptr;
        md << "| " << c.scene << " | " << c.config << " |";
        for (const auto& name : columns) {
            const Quartiles* q = c.pass(name);
            const Quartiles* bq = b ? b->pass(name) : nullptr;
            md << " " << (q ? ms(*q) : std::string("—"));
            if (b) md << (q ? was(q->median, bq ? bq->median : 0.0) : bq ? formatNumber(" ← was %.2f", bq->median) : "");
            md << " |";
        }
        md << " " << formatNumber("%.2f", gpuSum(c)) << (b ? was(gpuSum(c), gpuSum(*b)) : "") << " | " << ms(c.frame)
           << (b ? was(c.frame.median, b->frame.median) : "") << " | " << ms(c.fetch)
           << (b ? was(c.fetch.median, b->fetch.median) : "") << " | " << formatNumber("%.2f", fetchRatio(c))
           << (b ? formatNumber(" ← was %.2f", fetchRatio(*b)) : "") << " |\n";
    }
    return md.str();
}

} // namespace rtgi::bench
