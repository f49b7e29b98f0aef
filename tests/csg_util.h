// Shared by the tests that build analytic shapes: a CSG solid from a line of YAML.
#pragma once

#include <string>

#include "pipeline/engine/config.h"
#include "stages/assets/csg.h"

namespace aff::test {

/// Parses a CSG node; throws ConfigError (with `file` and `context` in its messages) when invalid.
inline CsgNode csgFromYaml(const std::string& yaml, const std::string& file = "t.yaml",
                           const std::string& context = "test") {
  Diagnostics diag;
  CsgNode n = parseCsg(parseYaml(yaml, file), context, diag);
  diag.throwIfAny();
  return n;
}

}  // namespace aff::test
