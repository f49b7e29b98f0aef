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

/// The Ride checks' rider: two feet (soles 25 cm long at z = 0, x = +-0.25) under a body whose
/// underside, 30 cm up, sits on the seat.
inline const char* riderCsg() {
  return "{union: [{box: {size: [0.08, 0.25, 0.05], center: [0.25, 0, 0.025]}}, "
         "{box: {size: [0.08, 0.25, 0.05], center: [-0.25, 0, 0.025]}}, "
         "{box: {size: [0.6, 0.3, 0.4], center: [0, 0, 0.5]}}]}";
}

}  // namespace aff::test
