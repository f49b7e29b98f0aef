// Selecting items by name: the shell globs (`scene00*_00`, `Place-*`) that stage options accept.
#pragma once

#include <string>
#include <vector>

namespace aff {

/// True if `pattern` has glob characters (*, ?, [).
bool isGlob(const std::string& pattern);
/// True if `name` matches any of the shell globs in `patterns`; an empty list matches everything.
bool matchesAny(const std::string& name, const std::vector<std::string>& patterns);

}  // namespace aff
