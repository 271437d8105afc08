#pragma once
// All-or-nothing output: every file of a conversion is written to a temporary beside its
// final name and renamed into place only when all of them are complete.
//
//     rtgi::AtomicOutput out;
//     auto objTmp = out.add("scene/out.obj");   // "scene/.out.tmp-4242.obj"
//     auto mtlTmp = out.add("scene/out.mtl");
//     writeBoth(objTmp, mtlTmp);                // may throw: the destructor removes the temps
//     out.commit();                             // rename in the order added (commit(true): fsync first)
//
// The temporary keeps the final extension (OpenMesh picks its writer by extension) and is
// named `.STEM.tmp-PID.EXT`, so a leftover is recognisable and its writer identifiable.
// An existing file at a final name is never touched before commit(); rename(2) replaces
// it atomically, so a killed or crashed process never leaves a partial file under a final
// name. Surviving a power cut as well needs the data on disk before the rename: commit(true)
// fsync()s every temporary first (on this project's test machine that cost 0.6 s for a
// 10 MB file, four times the whole conversion, so it is the caller's choice). On SIGINT, SIGTERM, SIGHUP and SIGPIPE the temporaries of every live
// AtomicOutput are unlinked before the process dies. SIGKILL (or a power cut) cannot be
// caught: then `.STEM.tmp-PID.EXT` files stay behind, and the old outputs stay intact.
//
// Multi-file outputs (OBJ + MTL, frame sequences) are renamed one by one in the order
// they were added; add the MTL before the OBJ that names it, so no OBJ is ever in place
// without its MTL. A crash between two renames leaves the earlier ones renamed.
#include <cstddef>
#include <filesystem>
#include <vector>

namespace rtgi {

class AtomicOutput {
public:
    AtomicOutput();
    ~AtomicOutput();  // removes every temporary not yet committed
    AtomicOutput(const AtomicOutput&) = delete;
    AtomicOutput& operator=(const AtomicOutput&) = delete;

    // Reserves a temporary for `finalPath` and returns its path (nothing is created).
    std::filesystem::path add(const std::filesystem::path& finalPath);
    // Renames every temporary into place in the order added; with `sync`, fsync()s each
    // first. Throws rtgi::Error naming the file when one is missing or cannot be moved.
    void commit(bool sync = false);

    const std::vector<std::filesystem::path>& finals() const { return finals_; }

    // The temporary name for `finalPath` in process `pid`.
    static std::filesystem::path temporaryFor(const std::filesystem::path& finalPath, long pid);

private:
    std::vector<std::filesystem::path> finals_, temps_;
    std::vector<int> slots_;  // entries in the signal handler's table
    bool committed_ = false;
};

} // namespace rtgi
