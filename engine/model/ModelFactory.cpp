#include "model/ModelFactory.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <memory>

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include "model/C3dsModel.h"
#include "model/CMd2Model.h"
#include "model/CObjModel.h"
#include "model/TexturePaths.h"

namespace rtgi {

namespace {
std::string lowerExtension(const std::string& name) {
    std::string e = std::filesystem::path(name).extension().string();
    std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return e;
}
} // namespace

const char* toString(ModelFormat f) {
    switch (f) {
    case ModelFormat::ThreeDS: return "3ds";
    case ModelFormat::Obj: return "obj";
    case ModelFormat::Md2: return "md2";
    case ModelFormat::Unknown: break;
    }
    return "unknown";
}

ModelFormat detectFormat(std::span<const std::byte> head, const std::string& name) {
    auto b = [&](std::size_t i) { return i < head.size() ? std::uint8_t(head[i]) : 0; };
    if (head.size() >= 4 && b(0) == 'I' && b(1) == 'D' && b(2) == 'P' && b(3) == '2') return ModelFormat::Md2;
    if (head.size() >= 2 && b(0) == 0x4D && b(1) == 0x4D) return ModelFormat::ThreeDS;
    std::string e = lowerExtension(name);
    if (e == ".obj") return ModelFormat::Obj;
    if (e == ".3ds") return ModelFormat::ThreeDS;
    if (e == ".md2") return ModelFormat::Md2;
    return ModelFormat::Unknown;
}

std::vector<std::byte> readFileBytes(const std::filesystem::path& path) {
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path.string().c_str(), "rb"), &std::fclose);
    if (!f) throw Error(path.string(), "cannot open file");
    if (std::fseek(f.get(), 0, SEEK_END) != 0) throw Error(path.string(), "cannot seek");
    long size = std::ftell(f.get());
    if (size < 0) throw Error(path.string(), "cannot tell size (not a regular file?)");
    std::fseek(f.get(), 0, SEEK_SET);
    std::vector<std::byte> bytes(static_cast<std::size_t>(size));
    if (size && std::fread(bytes.data(), 1, bytes.size(), f.get()) != bytes.size())
        throw Error(path.string(), "read failed");
    return bytes;
}

namespace {
// The model file mapped read-only: no zero-filled buffer, no copy, pages arrive as the
// parser reads them. Falls back to reading when mapping is not possible (pipes, empty).
class MappedFile {
public:
    explicit MappedFile(const std::filesystem::path& path) {
        int fd = ::open(path.string().c_str(), O_RDONLY | O_CLOEXEC);
        if (fd < 0) throw Error(path.string(), "cannot open file");
        struct stat st {};
        if (::fstat(fd, &st) == 0 && S_ISREG(st.st_mode) && st.st_size > 0) {
            void* p = ::mmap(nullptr, std::size_t(st.st_size), PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd, 0);
            if (p != MAP_FAILED) {
                data_ = static_cast<const std::byte*>(p);
                size_ = std::size_t(st.st_size);
            }
        }
        ::close(fd);
        if (!data_) {
            fallback_ = readFileBytes(path);
            data_ = fallback_.data();
            size_ = fallback_.size();
        }
    }
    ~MappedFile() {
        if (fallback_.empty() && data_) ::munmap(const_cast<std::byte*>(data_), size_);
    }
    MappedFile(const MappedFile&) = delete;
    MappedFile& operator=(const MappedFile&) = delete;
    std::span<const std::byte> bytes() const { return {data_, size_}; }

private:
    const std::byte* data_ = nullptr;
    std::size_t size_ = 0;
    std::vector<std::byte> fallback_;
};
} // namespace

C3DModel loadModelFromMemory(std::span<const std::byte> data, const std::string& name, const LoadOptions& options) {
    C3DModel m;
    switch (detectFormat(data, name)) {
    case ModelFormat::ThreeDS: m = C3dsModel(data, name, options); break;
    case ModelFormat::Md2: m = CMd2Model(data, name, options); break;
    case ModelFormat::Obj: m = CObjModel(data, name, options); break;
    case ModelFormat::Unknown:
        throw Error(where(name, 0), "unsupported format (expected 3DS, OBJ or MD2)");
    }
    m.validate();
    return m;
}

C3DModel loadModel(const std::filesystem::path& path, LoadOptions options) {
    const std::filesystem::path dir = path.parent_path();
    if (!options.readFile)
        options.readFile = [dir](const std::string& rel) -> std::optional<std::vector<std::byte>> {
            auto p = resolveRelative(dir, rel);
            if (p.empty()) return std::nullopt;
            return readFileBytes(p);
        };
    MappedFile file(path);
    C3DModel m = loadModelFromMemory(file.bytes(), path.string(), options);
    resolveTexturePaths(m, dir);
    return m;
}

} // namespace rtgi
