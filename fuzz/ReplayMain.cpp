// Replays a fuzz corpus through a harness without libFuzzer: links with one fuzz_*.cpp and
// calls its LLVMFuzzerTestOneInput on every file of the folder given, in name order, so
// every committed seed and every input that once crashed runs in an ordinary test build.
//
//     rtgi_fuzz_replay_obj fuzz/corpus/obj     ->  "replayed 23 inputs from fuzz/corpus/obj"
//
// Exit 0 when every input ran; 1 when the folder is missing, holds no files or a file
// cannot be read (a corpus that is not there must not pass as an empty one). A finding
// aborts inside the harness, which fails the test with the harness's message.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);
// Optional in a harness, as in libFuzzer.
extern "C" __attribute__((weak)) int LLVMFuzzerInitialize(int* argc, char*** argv);

int main(int argc, char** argv) {
    namespace fs = std::filesystem;
    if (argc != 2) {
        std::fprintf(stderr, "usage: %s CORPUS_DIR\n", argv[0]);
        return 2;
    }
    const fs::path dir = argv[1];
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) {
        std::fprintf(stderr, "%s: corpus folder missing\n", dir.c_str());
        return 1;
    }
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(dir, ec))
        if (entry.is_regular_file()) files.push_back(entry.path());
    if (ec) {
        std::fprintf(stderr, "%s: cannot list the corpus folder: %s\n", dir.c_str(), ec.message().c_str());
        return 1;
    }
    if (files.empty()) {
        std::fprintf(stderr, "%s: corpus folder holds no inputs\n", dir.c_str());
        return 1;
    }
    std::sort(files.begin(), files.end());
    if (LLVMFuzzerInitialize) LLVMFuzzerInitialize(&argc, &argv);
    for (const auto& file : files) {
        // Exactly the file's bytes in a buffer of their own, as libFuzzer passes them: a read
        // past the end is then caught by ASan in the sanitizer build.
        const std::uintmax_t size = fs::file_size(file, ec);
        std::vector<std::uint8_t> input(ec ? 0 : std::size_t(size));
        std::ifstream in(file, std::ios::binary);
        if (ec || !in.read(reinterpret_cast<char*>(input.data()), std::streamsize(input.size()))) {
            std::fprintf(stderr, "%s: cannot read\n", file.c_str());
            return 1;
        }
        LLVMFuzzerTestOneInput(input.data(), input.size());
    }
    std::printf("replayed %zu inputs from %s\n", files.size(), dir.c_str());
    return 0;
}
