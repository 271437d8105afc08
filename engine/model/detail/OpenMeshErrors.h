#pragma once
// What OpenMesh says while it reads or writes for us: omerr() goes into a string for the
// time a CaptureOpenMeshErrors lives (omlog and omout are silenced meanwhile), so the error
// we throw can say why.
//
//     rtgi::detail::CaptureOpenMeshErrors capture;
//     if (!OpenMesh::IO::read_mesh(mesh, name, opt)) throw Error(name, "OpenMesh: " + capture.said());
#include <sstream>
#include <string>

namespace rtgi::detail {

class CaptureOpenMeshErrors {
public:
    CaptureOpenMeshErrors();
    ~CaptureOpenMeshErrors();
    CaptureOpenMeshErrors(const CaptureOpenMeshErrors&) = delete;
    CaptureOpenMeshErrors& operator=(const CaptureOpenMeshErrors&) = delete;
    // What OpenMesh said so far, one line (newlines as ';', trailing blanks cut).
    std::string said();

private:
    std::ostringstream text_;
    std::ostringstream* previous_;
};

} // namespace rtgi::detail
