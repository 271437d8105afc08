#include "model/ModelFactory.h"

#include <cstdio>
#include <memory>

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include "model/TexturePaths.h"

namespace rtgi {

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

namespace {
// Enough of the file for every format's magic bytes, without mapping all of it: a format
// read by its own library (OpenMesh) opens the file itself.
std::vector<std::byte> fileHead(const std::filesystem::path& path) {
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path.string().c_str(), "rb"), &std::fclose);
    if (!f) throw Error(path.string(), "cannot open file");
    std::vector<std::byte> head(16);
    head.resize(std::fread(head.data(), 1, head.size(), f.get()));
    return head;
}

const ModelFormatInfo& formatOf(std::span<const std::byte> head, const std::string& name) {
    const std::optional<ModelFormat> f = detectFormat(head, name);
    if (!f) throw Error(where(name, 0), "unsupported format (expected " + formatLabels() + ")");
    return formatInfo(*f);
}
} // namespace

C3DModel loadModelFromMemory(std::span<const std::byte> data, const std::string& name, const LoadOptions& options) {
    const ModelFormatInfo& f = formatOf(data, name);
    if (!f.fromMemory) throw Error(name, std::string(f.label) + " is read from files only, not from memory");
    C3DModel m = f.fromMemory(data, name, options);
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
    C3DModel m;
    const ModelFormatInfo& f = formatOf(fileHead(path), path.string());
    if (f.fromFile) {
        m = f.fromFile(path, options);
    } else {
        MappedFile file(path);
        m = f.fromMemory(file.bytes(), path.string(), options);
    }
    m.validate();
    resolveTexturePaths(m, dir);
    return m;
}

} // namespace rtgi
