#include "pipeline/core/names.h"

#include <fnmatch.h>

#include <algorithm>

namespace aff {

bool isGlob(const std::string& pattern) { return pattern.find_first_of("*?[") != std::string::npos; }

bool matchesAny(const std::string& name, const std::vector<std::string>& patterns) {
  return patterns.empty() || std::any_of(patterns.begin(), patterns.end(), [&](const std::string& p) {
           return ::fnmatch(p.c_str(), name.c_str(), 0) == 0;
         });
}

}  // namespace aff
