#pragma once
// Runs one of the project's programs as a user would (a separate process), capturing its
// output and exit status. Arguments are passed as a vector: no shell, no quoting.
#include <string>
#include <vector>

namespace rtgi::test {

struct ProgramResult {
    int exitCode = -1;     // -1: did not exit normally (signal, or could not start)
    std::string output;    // stdout and stderr together
};

ProgramResult runProgram(const std::string& path, const std::vector<std::string>& args,
                         const std::vector<std::string>& extraEnvironment = {});

} // namespace rtgi::test
