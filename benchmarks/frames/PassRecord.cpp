#include "frames/PassRecord.h"

#include <fstream>
#include <sstream>

#include "core/Error.h"
#include "scene/JsonReader.h"

namespace rtgi::bench {
namespace {

using json = nlohmann::json;
constexpr const char* kFormat = "rtgi-bench --thesis-table passes 1";

json toJson(const Quartiles& q) { return {{"q1", q.q1}, {"median", q.median}, {"q3", q.q3}}; }

// A key the record must have: its absence is named like any other mistake.
const json& need(const JsonReader& r, const json& j, const std::string& ptr, const char* key) {
    if (!j.contains(key)) r.fail(ptr, std::string("missing key '") + key + "'");
    return j.at(key);
}

Quartiles readQuartiles(const JsonReader& r, const json& j, const std::string& ptr, std::initializer_list<const char*> keys) {
    r.object(j, ptr, keys);
    Quartiles q;
    q.q1 = r.number(need(r, j, ptr, "q1"), ptr + "/q1");
    q.median = r.number(need(r, j, ptr, "median"), ptr + "/median");
    q.q3 = r.number(need(r, j, ptr, "q3"), ptr + "/q3");
    if (q.q1 < 0 || q.q1 > q.median || q.median > q.q3) r.fail(ptr, "expected 0 <= q1 <= median <= q3");
    return q;
}

} // namespace

const Quartiles* PassCell::pass(const std::string& name) const {
    for (const auto& [n, q] : passes)
        if (n == name) return &q;
    return nullptr;
}

const PassCell* PassRecord::find(const std::string& table, const std::string& scene, const std::string& config) const {
    for (const PassCell& c : cells)
        if (c.table == table && c.scene == scene && c.config == config) return &c;
    return nullptr;
}

PassCell toCell(std::string table, std::string scene, std::string config, const FrameStats& st) {
    PassCell c{std::move(table), std::move(scene), std::move(config), {}, st.frameSpread, st.fetchSpread};
    for (const std::string& p : st.passOrder) c.passes.emplace_back(p, st.passSpread.at(p));
    return c;
}

void savePassRecord(const std::string& file, const PassRecord& record) {
    json cells = json::array();
    for (const PassCell& c : record.cells) {
        json passes = json::array();
        for (const auto& [name, q] : c.passes) {
            json p = toJson(q);
            p["pass"] = name;
            passes.push_back(p);
        }
        cells.push_back(json{{"table", c.table}, {"scene", c.scene}, {"config", c.config}, {"frame", toJson(c.frame)},
                         {"fetch", toJson(c.fetch)}, {"passes", passes}});
    }
    const json j = {{"format", kFormat}, {"size", record.size}, {"renderer", record.renderer}, {"cells", cells}};
    std::ofstream out(file, std::ios::trunc);
    out << j.dump(1) << "\n";
    if (!out) throw Error(file, "cannot write");
}

PassRecord loadPassRecord(const std::string& file) {
    std::ifstream in(file);
    if (!in) throw Error(file, "cannot open");
    std::stringstream text;
    text << in.rdbuf();
    json j;
    try {
        j = json::parse(text.str());
    } catch (const json::parse_error& e) {
        // nlohmann's message carries the line and column of the mistake.
        throw Error(file, std::string("not JSON: ") + e.what());
    }
    const JsonReader r(file);
    r.object(j, "", {"format", "size", "renderer", "cells"});
    if (r.string(need(r, j, "", "format"), "/format") != kFormat)
        r.fail("/format", std::string("expected \"") + kFormat + "\" (a file written by rtgi-bench --thesis-table --save)");
    PassRecord rec;
    rec.size = r.string(need(r, j, "", "size"), "/size");
    rec.renderer = r.string(need(r, j, "", "renderer"), "/renderer");
    const json& cells = need(r, j, "", "cells");
    if (!cells.is_array()) r.fail("/cells", std::string("expected an array, got ") + cells.type_name());
    for (std::size_t i = 0; i < cells.size(); ++i) {
        const std::string at = "/cells/" + std::to_string(i);
        const json& c = cells[i];
        r.object(c, at, {"table", "scene", "config", "frame", "fetch", "passes"});
        PassCell cell;
        cell.table = r.string(need(r, c, at, "table"), at + "/table");
        cell.scene = r.string(need(r, c, at, "scene"), at + "/scene");
        cell.config = r.string(need(r, c, at, "config"), at + "/config");
        cell.frame = readQuartiles(r, need(r, c, at, "frame"), at + "/frame", {"q1", "median", "q3"});
        cell.fetch = readQuartiles(r, need(r, c, at, "fetch"), at + "/fetch", {"q1", "median", "q3"});
        const json& passes = need(r, c, at, "passes");
        if (!passes.is_array()) r.fail(at + "/passes", std::string("expected an array, got ") + passes.type_name());
        for (std::size_t k = 0; k < passes.size(); ++k) {
            const std::string pat = at + "/passes/" + std::to_string(k);
            const std::string name = r.string(need(r, passes[k], pat, "pass"), pat + "/pass");
            if (cell.pass(name)) r.fail(pat + "/pass", "pass '" + name + "' appears twice");
            cell.passes.emplace_back(name, readQuartiles(r, passes[k], pat, {"pass", "q1", "median", "q3"}));
        }
        if (rec.find(cell.table, cell.scene, cell.config)) r.fail(at, cell.key() + " appears twice");
        rec.cells.push_back(std::move(cell));
    }
    return rec;
}

void requireSameCells(const std::string& file, const PassRecord& before, const PassRecord& now) {
    const JsonReader r(file);
    if (before.size != now.size) r.fail("/size", "measured at " + before.size + ", this run at " + now.size);
    for (std::size_t i = 0; i < before.cells.size(); ++i) {
        const PassCell& c = before.cells[i];
        if (!now.find(c.table, c.scene, c.config))
            r.fail("/cells/" + std::to_string(i), c.key() + " is not measured by this run");
    }
    for (const PassCell& c : now.cells)
        if (!before.find(c.table, c.scene, c.config)) r.fail("/cells", "has no " + c.key() + ", which this run measures");
}

} // namespace rtgi::bench
