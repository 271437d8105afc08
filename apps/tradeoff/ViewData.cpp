#include "ViewData.h"

#include <algorithm>
#include <iostream>
#include <string>

#include <glm/gtc/quaternion.hpp>

#include "Format.h"
#include "ViewReference.h"
#include "core/Error.h"
#include "reference/HeatMap.h"
#include "reference/Metrics.h"

namespace rtgi::tradeoff {

reference::ScreenSpaceLimitOptions limitOptions(const Options& o, const reference::ReferenceOptions& ro,
                                               const reference::ReferenceResult& ref) {
    reference::ScreenSpaceLimitOptions lo;
    lo.radius = ro.radius;
    for (float f : kThicknessFactors) lo.thicknesses.push_back(f * ro.radius);
    lo.raysPerPixel = ref.rays;
    lo.maxRays = o.limitRays;
    lo.originOffset = ro.originOffset;
    lo.seed = ro.seed;
    lo.cacheDir = o.cacheDir;
    return lo;
}

void setView(Bench& bench, const LoadedScene& s, const SceneDef::View& v) {
    bench.resetScene();
    CSceneNode& node = bench.scene().root().addChild("model");
    node.setRotation(glm::angleAxis(glm::radians(s.def.rotateX), glm::vec3(1, 0, 0)));
    node.addEntity({.mesh = s.mesh});
    bench.scene().update(0.0);
    bench.camera().setPerspective(glm::radians(s.def.fov), s.framing.nearPlane, s.framing.farPlane);
    bench.camera().lookAt(v.eye, v.target);
}

ViewData integrate(Bench& bench, const Options& o, const LoadedScene& s, std::size_t sceneIndex, int vi,
                   const std::vector<int>& radii, bool withLimit) {
    const int w = int(bench.width()), h = int(bench.height());
    const std::string tag = s.def.name + " v" + std::to_string(vi) + " " + std::to_string(w) + "x" + std::to_string(h);
    const SceneDef::View& v = s.def.views[std::size_t(vi)];
    setView(bench, s, v);
    bench.run(ao::AOSettings{.method = ao::AOMethod::SSAO}, 0, 1);   // one frame for the G-buffer
    const EyeGeometry geo = gatherEyeGeometry(bench.scene(), bench.camera().viewDouble());
    const reference::ReferenceScene rs(geo.xyz, geo.indices);
    const GBufferReadback readback = readGBuffer(bench.device(), bench.ao(), bench.camera(), w, h);
    SampleStats stats;
    const reference::GBufferSamples samples = gbufferSamples(readback, rs, &stats);
    progress("[" + tag + "] " + std::to_string(stats.covered) + " covered pixels, " + std::to_string(stats.rayNormals) +
             " ray-cast normals, " + std::to_string(stats.fallbackNormals) + " fallbacks, " + std::to_string(stats.depthMismatch) +
             " depth mismatches");
    if (stats.covered == 0) throw Error(tag, "the view sees nothing");
    ViewData d{sceneIndex, vi, v.fit, w, h, samples.covered, {}, {}};
    nlohmann::json refJson = nlohmann::json::array();
    for (int ri : radii) {
        reference::ReferenceOptions ro;
        ro.radius = s.radii[std::size_t(ri)];
        ro.minRays = o.minRays;
        ro.maxRays = o.maxRays;
        ro.targetStdError = o.targetError;
        ro.threads = o.threads;
        ro.cacheDir = o.cacheDir;
        int lastPct = -1;
        ro.progress = [&](float f) {
            const int pct = int(f * 100);
            if (pct / 10 != lastPct / 10) {
                std::cerr << "\r[" << tag << "] reference r" << ri << " " << pct << "%   " << std::flush;
                lastPct = pct;
            }
            return true;
        };
        RadiusData rd;
        rd.ref = reference::computeReferenceAO(rs, samples, ro);
        std::cerr << "\r";
        if (withLimit) {
            const reference::ScreenSpaceLimitOptions lo = limitOptions(o, ro, rd.ref);
            rd.limit = reference::computeScreenSpaceLimit(samples, {.scale = readback.scale, .ortho = readback.ortho}, lo);
            rd.limitInfDb = reference::compareAO(rd.limit.infinite, rd.ref.ao, samples.covered, w, h).psnrSrgbVisibility;
            for (const auto& layer : rd.limit.finite)
                rd.limitDb.push_back(reference::compareAO(layer, rd.ref.ao, samples.covered, w, h).psnrSrgbVisibility);
            rd.bestT = std::size_t(std::max_element(rd.limitDb.begin(), rd.limitDb.end()) - rd.limitDb.begin());
        }
        double meanAo = 0, meanErr = 0;
        for (std::size_t i = 0; i < rd.ref.ao.size(); ++i)
            if (samples.covered[i]) meanAo += rd.ref.ao[i], meanErr += rd.ref.stdError[i];
        meanAo /= double(stats.covered);
        meanErr /= double(stats.covered);
        progress("[" + tag + "] r" + std::to_string(ri) + " (radius " + fmt(ro.radius, 3) + "): reference " +
                 (rd.ref.fromCache ? "from cache" : fmt(rd.ref.seconds, 1) + " s") + ", mean AO " + fmt(meanAo, 3) +
                 (!withLimit ? std::string()
                             : "; screen-space limit " + (rd.limit.fromCache ? "from cache" : fmt(rd.limit.seconds, 1) + " s") + ", " +
                                   fmt(rd.limitInfDb) + " dB at T=inf, " + fmt(rd.bestDb()) + " dB at T=" + fmt(kThicknessFactors[rd.bestT], 1) + "R"));
        const std::string base = s.def.name + "-v" + std::to_string(vi) + "-r" + std::to_string(ri) + (w == o.width && h == o.height ? "" : "-" + std::to_string(w));
        reference::writeVisibilityImage(o.out / "heatmaps" / (base + "-reference.png"), flipRows(rd.ref.ao, w, h),
                                        flipRows(samples.covered, w, h), w, h);
        nlohmann::json refInfo = {{"radiusIndex", ri}, {"radius", ro.radius}, {"seconds", rd.ref.seconds}, {"fromCache", rd.ref.fromCache},
                        {"totalRays", rd.ref.totalRays}, {"meanAO", meanAo}, {"meanStdError", meanErr},
                        {"invalidPixels", rd.ref.invalidPixels}};
        if (withLimit) {
            reference::writeVisibilityImage(o.out / "heatmaps" / (base + "-limit.png"), flipRows(rd.bestLimit(), w, h),
                                            flipRows(samples.covered, w, h), w, h);
            refInfo["limit"] = {{"thicknessFactors", kThicknessFactors}, {"psnrSrgbInfinite", num(rd.limitInfDb)},
                                {"psnrSrgb", rd.limitDb}, {"bestThicknessFactor", kThicknessFactors[rd.bestT]},
                                {"seconds", rd.limit.seconds}, {"fromCache", rd.limit.fromCache}};
        }
        refJson.push_back(refInfo);
        d.radius.emplace(ri, std::move(rd));
    }
    d.info = {{"scene", s.def.name}, {"view", vi}, {"use", v.fit ? "fit" : "test"}, {"width", w}, {"height", h},
              {"eye", {v.eye.x, v.eye.y, v.eye.z}}, {"target", {v.target.x, v.target.y, v.target.z}},
              {"coveredPixels", stats.covered}, {"rayNormals", stats.rayNormals}, {"fallbackNormals", stats.fallbackNormals},
              {"depthMismatch", stats.depthMismatch}, {"references", refJson}};
    return d;
}

} // namespace rtgi::tradeoff
