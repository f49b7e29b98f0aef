// The oracle's table of one run in one scene, `oracle/<run>/<scene>.csv` (and `_refined.csv`), as
// evaluate.affordances writes it: one row per judged prediction with scene, test_point, pair,
// category, orientation, score, valid, reason, the oracle's measures and lands_on. Read by
// render.audit, which renders a sample of them for a person to check.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace aff {

struct JudgedRow {
  std::string scene;
  unsigned long long testPoint = 0;
  std::string pair, category;
  int orientation = 0;
  double score = 0;
  bool valid = false;
  std::string reason;
  std::string measures;  // the measure columns as written (inside .. outlet_sectors), for captions
  std::string landsOn;   // the afforded place it landed on, or empty
};

/// Every row in file order. Throws aff::Error "<file>: ..." for a missing column or
/// "<file>:<line>: ..." for a row with the wrong number of fields or a bad number.
std::vector<JudgedRow> readVerdictsCsv(const std::filesystem::path& path);

}  // namespace aff
