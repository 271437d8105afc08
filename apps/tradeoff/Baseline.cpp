#include "Baseline.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "JsonFile.h"
#include "core/Error.h"
#include "core/Numbers.h"

namespace rtgi::tradeoff {
namespace {

// The tool writes a PSNR of identical images (+infinity) as null; tables cap it at 99 dB.
double psnrOf(const nlohmann::json& metrics, const char* name) {
    const nlohmann::json& v = metrics.at(name);
    return v.is_null() ? 99.0 : std::min(v.get<double>(), 99.0);
}

BaselineRun::Psnr psnrsOf(const nlohmann::json& result) {
    const nlohmann::json& m = result.at("metrics");
    return {psnrOf(m, "psnrLinear"), psnrOf(m, "psnrSrgbVisibility")};
}

std::string signedDb(double v) { return (v >= 0 ? "+" : "") + fixed(v, 3); }

} // namespace

std::string measurementKey(const nlohmann::json& r) {
    return r.at("scene").get<std::string>() + " v" + std::to_string(r.at("view").get<int>()) + " " +
           std::to_string(r.at("width").get<int>()) + "x" + std::to_string(r.value("height", r.at("width").get<int>())) + " " +
           r.at("method").get<std::string>() + ": " + r.at("settings").get<std::string>();
}

BaselineRun::Measurements measurementsOf(const std::vector<const nlohmann::json*>& lists) {
    BaselineRun::Measurements out;
    for (const nlohmann::json* list : lists)
        for (const nlohmann::json& r : *list) out.emplace(measurementKey(r), psnrsOf(r));
    return out;
}

BaselineRun loadBaseline(const std::filesystem::path& file) {
    const nlohmann::json j = readJsonFile(file, "the baseline");
    BaselineRun run;
    run.file = file.string();
    std::string where = "options";
    try {
        if (!j.is_object() || j.value("tool", std::string()) != "rtgi-tradeoff")
            throw Error(file.string(), "not an rtgi-tradeoff tradeoff.json (no \"tool\": \"rtgi-tradeoff\")");
        run.command = j.value("command", std::string());
        const nlohmann::json& o = j.at("options");
        run.options = {o.at("warmupFrames").get<int>(), o.at("timedFrames").get<int>(), o.at("radiusFractions").get<std::vector<double>>()};
        for (const char* list : {"results", "targetResults"}) {
            if (!j.contains(list)) continue;
            std::size_t i = 0;
            for (const nlohmann::json& r : j.at(list)) {
                where = std::string(list) + "[" + std::to_string(i++) + "]";   // for a message about this entry
                run.measurements.emplace(measurementKey(r), psnrsOf(r));
            }
        }
    } catch (const nlohmann::json::exception& e) {
        throw Error(file.string(), where + ": " + e.what());
    }
    if (run.measurements.empty()) throw Error(file.string(), "no results to compare with");
    return run;
}

std::optional<std::string> baselineMismatch(const BaselineRun& old, const BaselineRun::Options& now) {
    const BaselineRun::Options& was = old.options;
    if (was.warmupFrames != now.warmupFrames || was.timedFrames != now.timedFrames)
        return old.file + " was run with --frames " + std::to_string(was.timedFrames) + " --warmup " + std::to_string(was.warmupFrames) +
               ", this run has --frames " + std::to_string(now.timedFrames) + " --warmup " + std::to_string(now.warmupFrames) +
               " (GTAO and the bitmask accumulate every frame, so their PSNRs would differ for that alone)";
    bool same = was.radiusFractions.size() == now.radiusFractions.size();
    for (std::size_t i = 0; same && i < was.radiusFractions.size(); ++i)
        same = std::abs(was.radiusFractions[i] - now.radiusFractions[i]) <= 1e-6;
    if (!same) return old.file + " has other AO radii (radiusFractions) than this run's views file, so r0, r1, ... mean other radii";
    return std::nullopt;
}

BaselineComparison compareWithBaseline(const BaselineRun& old, const BaselineRun::Measurements& now) {
    BaselineComparison c;
    c.file = old.file;
    c.command = old.command;
    std::vector<BaselineChange> losses;
    for (const auto& [key, psnr] : now) {
        auto it = old.measurements.find(key);
        if (it == old.measurements.end()) {
            ++c.onlyHere;
            continue;
        }
        ++c.matched;
        const BaselineChange d{key, psnr.linear - it->second.linear, psnr.srgb - it->second.srgb};
        const double worse = std::min(d.linear, d.srgb), most = std::max(std::abs(d.linear), std::abs(d.srgb));
        if (most <= BaselineComparison::kUnchangedDb) {
            ++c.unchanged;
        } else if (worse >= -BaselineComparison::kUnchangedDb) {
            ++c.better;
        } else {
            ++(worse >= -BaselineComparison::kSmallLossDb ? c.smallLoss : c.loss);
            losses.push_back(d);
        }
    }
    for (const auto& [key, psnr] : old.measurements)
        if (!now.count(key)) ++c.onlyInBaseline;
    std::sort(losses.begin(), losses.end(), [](const BaselineChange& a, const BaselineChange& b) {
        return std::min(a.linear, a.srgb) < std::min(b.linear, b.srgb);
    });
    if (losses.size() > 10) losses.resize(10);
    c.largestLosses = std::move(losses);
    return c;
}

std::string baselineMarkdown(const BaselineComparison& c) {
    std::ostringstream md;
    md << "## Against the baseline\n\n";
    md << "Baseline: " << c.file << (c.command.empty() ? "" : " (made by `" + c.command + "`)") << ". " << c.matched
       << " measurements are in both runs (same scene, view, size, method and setting); " << c.onlyHere << " only in this run, "
       << c.onlyInBaseline << " only in the baseline. Each counts once, by the worse of its two PSNR changes (linear, sRGB):\n\n";
    md << "| unchanged (both within " << fixed(BaselineComparison::kUnchangedDb, 3) << " dB) | better | worse by at most "
       << fixed(BaselineComparison::kSmallLossDb, 2) << " dB | worse by more |\n|---|---|---|---|\n";
    md << "| " << c.unchanged << " | " << c.better << " | " << c.smallLoss << " | " << c.loss << " |\n\n";
    if (c.largestLosses.empty()) {
        md << "No measurement is less accurate than in the baseline.\n\n";
        return md.str();
    }
    md << "The largest losses (dB, this run minus the baseline):\n\n| measurement | PSNR linear | PSNR sRGB |\n|---|---|---|\n";
    for (const BaselineChange& d : c.largestLosses) md << "| " << d.key << " | " << signedDb(d.linear) << " | " << signedDb(d.srgb) << " |\n";
    md << "\n";
    return md.str();
}

nlohmann::json baselineJson(const BaselineComparison& c) {
    nlohmann::json losses = nlohmann::json::array();
    for (const BaselineChange& d : c.largestLosses) losses.push_back({{"measurement", d.key}, {"psnrLinear", d.linear}, {"psnrSrgb", d.srgb}});
    return {{"file", c.file},         {"command", c.command},       {"matched", c.matched},     {"onlyHere", c.onlyHere},
            {"onlyInBaseline", c.onlyInBaseline}, {"unchanged", c.unchanged}, {"better", c.better}, {"smallLoss", c.smallLoss},
            {"loss", c.loss},         {"largestLosses", losses}};
}

} // namespace rtgi::tradeoff
