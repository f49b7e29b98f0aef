// Running a helper program (the report's python3) with its output captured in a log file: no shell,
// so paths with spaces or quotes are passed as they are.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace aff {

/// Runs `argv` (argv[0] a path, or a name looked up in PATH), its standard output and error appended
/// to `log`, and waits for it. Returns its exit status (128 + the signal's number when a signal ended
/// it). Throws aff::Error naming the program when it cannot be started.
int runProcess(const std::vector<std::string>& argv, const std::filesystem::path& log);

/// The last `lines` lines of a text file (for error messages); empty when it cannot be read.
std::string tailOf(const std::filesystem::path& file, int lines);

}  // namespace aff
