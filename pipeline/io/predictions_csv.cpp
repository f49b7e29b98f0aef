#include "pipeline/io/predictions_csv.h"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>

#include "pipeline/core/error.h"
#include "pipeline/io/atomic_file.h"

namespace aff {
namespace {

// The columns in the order they are written.
enum Column {
  kScene,
  kTestPoint,
  kPointIndex,
  kX,
  kY,
  kZ,
  kPair,
  kCategory,
  kOrientation,
  kAngle,
  kScore,
  kPose0,
  kColumns = kPose0 + 16
};

const std::array<std::string, kColumns>& columnNames() {
  static const std::array<std::string, kColumns> names = [] {
    std::array<std::string, kColumns> n = {"scene", "test_point", "point_index", "x",     "y",    "z",
                                           "pair",  "category",   "orientation", "angle", "score"};
    for (int k = 0; k < 16; ++k) n[std::size_t(kPose0 + k)] = "m" + std::to_string(k / 4) + std::to_string(k % 4);
    return n;
  }();
  return names;
}

void checkName(const std::string& value, const char* column) {
  if (value.find_first_of(",\"\r\n") != std::string::npos)
    throw Error(std::string("predictions table: ") + column + " '" + value +
                "' holds a comma, a quote or a line break, which the CSV cannot carry");
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> fields;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = line.find(',', start);
    fields.push_back(line.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) return fields;
    start = comma + 1;
  }
}

}  // namespace

const std::string& predictionsCsvHeader() {
  static const std::string header = [] {
    std::string h;
    for (const auto& n : columnNames()) h += (h.empty() ? "" : ",") + n;
    return h + "\n";
  }();
  return header;
}

void appendPredictionRow(std::string& out, const Prediction& p) {
  checkName(p.scene, "scene");
  checkName(p.pair, "pair");
  checkName(p.category, "category");
  char buffer[64];
  out += p.scene;
  int n = std::snprintf(buffer, sizeof buffer, ",%llu,%u,%.6f,%.6f,%.6f,", (unsigned long long)p.testPoint,
                        p.pointIndex, p.position.x(), p.position.y(), p.position.z());
  out.append(buffer, std::size_t(n));
  out += p.pair;
  out += ',';
  out += p.category;
  // A score is in [0, 1] and an angle below 360, so these never reach the buffer's end; a position
  // could (1e300 m), hence the checked append below.
  n = std::snprintf(buffer, sizeof buffer, ",%d,%.3f,%.6f", p.orientation, p.angle, p.score);
  out.append(buffer, std::size_t(std::min<int>(n, int(sizeof buffer) - 1)));
  for (int k = 0; k < 16; ++k) {
    n = std::snprintf(buffer, sizeof buffer, ",%.6f", p.pose(k / 4, k % 4));
    out.append(buffer, std::size_t(std::min<int>(n, int(sizeof buffer) - 1)));
  }
  out += '\n';
}

void writePredictionsCsv(const std::filesystem::path& path, const std::vector<Prediction>& rows) {
  std::string csv = predictionsCsvHeader();
  for (const auto& p : rows) appendPredictionRow(csv, p);
  writeFileAtomic(path, csv);
}

void forEachPrediction(const std::filesystem::path& path, const std::function<void(const Prediction&)>& row) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path.string() + ": cannot open the predictions table");
  std::string line;
  if (!std::getline(in, line)) throw Error(path.string() + ": empty file, expected the predictions header");
  if (!line.empty() && line.back() == '\r') line.pop_back();
  const std::vector<std::string> header = split(line);
  std::array<std::size_t, kColumns> at{};
  for (std::size_t c = 0; c < kColumns; ++c) {
    const std::string& name = columnNames()[c];
    std::size_t found = header.size();
    for (std::size_t h = 0; h < header.size(); ++h)
      if (header[h] == name) {
        if (found != header.size()) throw Error(path.string() + ": column '" + name + "' appears twice in the header");
        found = h;
      }
    if (found == header.size())
      throw Error(path.string() + ": column '" + name + "' is missing from the header (expected: " +
                  predictionsCsvHeader().substr(0, predictionsCsvHeader().size() - 1) + ")");
    at[c] = found;
  }
  std::size_t number = 1;
  Prediction p;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const std::vector<std::string> f = split(line);
    const std::string where = path.string() + ":" + std::to_string(number) + ": ";
    if (f.size() != header.size())
      throw Error(where + std::to_string(f.size()) + " fields, the header has " + std::to_string(header.size()));
    auto field = [&](Column c) -> const std::string& { return f[at[c]]; };
    auto bad = [&](Column c, const char* kind) {
      return Error(where + "column '" + columnNames()[c] + "': '" + field(c) + "' is not " + kind);
    };
    auto real = [&](Column c) {
      const std::string& s = field(c);
      char* end = nullptr;
      errno = 0;
      const double v = std::strtod(s.c_str(), &end);
      if (s.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(v)) throw bad(c, "a finite number");
      return v;
    };
    auto whole = [&](Column c, unsigned long long max) {
      const std::string& s = field(c);
      char* end = nullptr;
      errno = 0;
      const unsigned long long v = std::strtoull(s.c_str(), &end, 10);
      if (s.empty() || s[0] == '-' || *end != '\0' || errno == ERANGE || v > max)
        throw bad(c, ("a whole number from 0 to " + std::to_string(max)).c_str());
      return v;
    };
    p.scene = field(kScene);
    p.testPoint = whole(kTestPoint, ~0ull);
    p.pointIndex = std::uint32_t(whole(kPointIndex, 0xffffffffull));
    p.position = Vec3d(real(kX), real(kY), real(kZ));
    p.pair = field(kPair);
    p.category = field(kCategory);
    if (p.pair.empty()) throw bad(kPair, "a pair name");
    p.orientation = int(whole(kOrientation, 359));
    p.angle = real(kAngle);
    p.score = real(kScore);
    if (p.score < 0 || p.score > 1) throw bad(kScore, "a score in [0, 1]");
    for (int k = 0; k < 16; ++k) p.pose(k / 4, k % 4) = real(Column(kPose0 + k));
    row(p);
  }
  if (in.bad()) throw Error(path.string() + ": read error");
}

std::vector<Prediction> readPredictionsCsv(const std::filesystem::path& path) {
  std::vector<Prediction> rows;
  forEachPrediction(path, [&](const Prediction& p) { rows.push_back(p); });
  return rows;
}

}  // namespace aff
