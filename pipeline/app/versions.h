// Versions of the project and of every library it is built against, for --version and run.json.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace aff {

const char* gitRevision();  // generated at build time (cmake/GitRevision.cmake)

/// (name, version) of each third-party library, compile-time versions from their headers.
std::vector<std::pair<std::string, std::string>> libraryVersions();

}  // namespace aff
