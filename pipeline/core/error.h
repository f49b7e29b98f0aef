// The project's exception type: every error a user can cause carries a message that names the file,
// key or item at fault and what is wrong with it.
#pragma once

#include <stdexcept>
#include <string>

namespace aff {

/// An error caused by input (a file, a config value, a scene) rather than by a bug. Its message is
/// complete and meant for the user as it is.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

/// Prefixes `message` with `context` (a file name, a scene name) unless it already starts with it.
std::string withContext(const std::string& context, const std::string& message);

}  // namespace aff
