#include "render/CShaderSource.h"

#include <fstream>
#include <sstream>

#include "core/Error.h"

namespace fs = std::filesystem;

namespace rtgi::render {
namespace {

std::string readText(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    if (!in) throw Error(p.string(), "cannot read shader file");
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

struct Assembler {
    const CResourceManager& resources;
    CShaderSource& out;
    std::vector<fs::path> stack;

    void add(const fs::path& path, int sourceNumber, const std::string& defines) {
        if (stack.size() > 16) throw Error(path.string(), "shader includes nested deeper than 16");
        for (const auto& p : stack)
            if (fs::equivalent(p, path)) throw Error(path.string(), "shader include cycle");
        stack.push_back(path);
        std::istringstream in(readText(path));
        std::string line;
        for (int n = 1; std::getline(in, line); ++n) {
            if (!line.empty() && line.back() == '\r') line.pop_back();
            std::string trimmed = line.substr(std::min(line.find_first_not_of(" \t"), line.size()));
            if (trimmed.rfind("#include", 0) == 0) {
                auto q1 = trimmed.find('"'), q2 = trimmed.rfind('"');
                if (q1 == std::string::npos || q2 == q1)
                    throw Error(whereLine(path.string(), std::uint64_t(n)), "expected #include \"file\"");
                const std::string name = trimmed.substr(q1 + 1, q2 - q1 - 1);
                fs::path target = path.parent_path() / name;
                if (!fs::exists(target)) {
                    auto found = resources.find(ResourceKind::Shader, name);
                    if (!found) throw Error(whereLine(path.string(), std::uint64_t(n)), "included file '" + name + "' not found");
                    target = *found;
                }
                out.includes.push_back(name);
                const int number = int(out.includes.size());
                out.text += "#line 1 " + std::to_string(number) + "\n";
                add(target, number, {});
                out.text += "#line " + std::to_string(n + 1) + " " + std::to_string(sourceNumber) + "\n";
                continue;
            }
            out.text += line + "\n";
            if (trimmed.rfind("#version", 0) == 0 && !defines.empty()) {
                out.text += defines;
                if (defines.back() != '\n') out.text += "\n";
                out.text += "#line " + std::to_string(n + 1) + " " + std::to_string(sourceNumber) + "\n";
            }
        }
        stack.pop_back();
    }
};

} // namespace

CShaderSource loadShaderSource(const CResourceManager& resources, const std::string& name, const std::string& defines) {
    CShaderSource s;
    s.name = name;
    Assembler a{resources, s, {}};
    a.add(resources.resolve(ResourceKind::Shader, name), 0, defines);
    return s;
}

ProgramDesc loadProgramSources(const CResourceManager& resources, const std::string& vertex, const std::string& fragment,
                               const std::string& defines) {
    CShaderSource vs = loadShaderSource(resources, vertex, defines);
    CShaderSource fs = loadShaderSource(resources, fragment, defines);
    ProgramDesc d;
    d.vertexSource = std::move(vs.text);
    d.fragmentSource = std::move(fs.text);
    d.vertexName = vertex;
    d.fragmentName = fragment;
    d.vertexIncludes = std::move(vs.includes);
    d.fragmentIncludes = std::move(fs.includes);
    d.label = vertex.substr(0, vertex.rfind('.'));
    return d;
}

ProgramDesc loadComputeSource(const CResourceManager& resources, const std::string& compute, const std::string& defines) {
    CShaderSource cs = loadShaderSource(resources, compute, defines);
    ProgramDesc d;
    d.computeSource = std::move(cs.text);
    d.computeName = compute;
    d.computeIncludes = std::move(cs.includes);
    d.label = compute.substr(0, compute.rfind('.'));
    return d;
}

} // namespace rtgi::render
