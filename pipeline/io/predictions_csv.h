// The predictions table, `<scene>.csv`: one header line, then one row per prediction with the
// columns scene, test_point, point_index, x, y, z, pair, category, orientation, angle, score and the
// 16 pose entries m00 .. m33 row-major. Numbers are written with fixed decimals (6; the angle 3), so
// reading a file and writing it again gives the same bytes. The reader finds columns by name (extra
// columns are allowed) and names the file, the line and the column of anything it cannot use.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "pipeline/core/prediction.h"

namespace aff {

/// The header line, with its newline.
const std::string& predictionsCsvHeader();
/// Appends one row (with its newline) to `out`. Throws aff::Error if the scene, pair or category
/// holds a comma, a quote or a line break (they would break the table).
void appendPredictionRow(std::string& out, const Prediction& p);
/// Writes the header and every row atomically.
void writePredictionsCsv(const std::filesystem::path& path, const std::vector<Prediction>& rows);

/// Calls `row` for every row in file order, without holding the table in memory (a table of every
/// score is large). Throws aff::Error "<file>: ..." for a missing column, or "<file>:<line>: column
/// '<name>': ..." for a value that is not a number of the column's kind or has the wrong number of
/// fields.
void forEachPrediction(const std::filesystem::path& path, const std::function<void(const Prediction&)>& row);
/// The whole table.
std::vector<Prediction> readPredictionsCsv(const std::filesystem::path& path);

}  // namespace aff
