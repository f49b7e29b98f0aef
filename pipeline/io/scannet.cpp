#include "pipeline/io/scannet.h"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <regex>
#include <sstream>
#include <string_view>

#include "pipeline/core/error.h"
#include "pipeline/core/names.h"
#include "pipeline/io/atomic_file.h"

namespace aff {
namespace fs = std::filesystem;

bool isScanNetId(const std::string& name) {
  static const std::regex id("scene[0-9]{4}_[0-9]{2}");
  return std::regex_match(name, id);
}

std::vector<std::string> findScenes(const fs::path& root, const std::vector<std::string>& patterns) {
  std::error_code ec;
  if (!fs::is_directory(root, ec)) throw Error(root.string() + ": scene root folder does not exist");
  std::vector<std::string> folders;
  for (const auto& entry : fs::directory_iterator(root, ec)) {
    // A folder that cannot be followed (a symlink loop, a dangling link) is still listed when it is
    // named like a scene: it fails as that scene, with its error, and the others are read.
    std::error_code entryError;
    const bool folder = entry.is_directory(entryError);
    const std::string name = entry.path().filename().string();
    if (folder || (entryError && isScanNetId(name))) folders.push_back(name);
  }
  if (ec) throw Error(root.string() + ": cannot list folder: " + ec.message());
  std::sort(folders.begin(), folders.end());
  std::vector<std::string> scenes;
  if (patterns.empty()) {
    std::copy_if(folders.begin(), folders.end(), std::back_inserter(scenes), isScanNetId);
    return scenes;
  }
  for (const auto& pattern : patterns) {
    // A plain name is taken as it is, so a missing scene is reported as that scene's failure.
    if (!isGlob(pattern)) {
      if (pattern.empty() || pattern == "." || pattern == ".." || pattern.find('/') != std::string::npos)
        throw Error(root.string() + ": '" + pattern + "' is not a scene folder name");
      scenes.push_back(pattern);
      continue;
    }
    bool matched = false;
    for (const auto& f : folders)
      if (matchesAny(f, {pattern})) {
        matched = true;
        scenes.push_back(f);
      }
    if (!matched) throw Error(root.string() + ": scene pattern '" + pattern + "' matches no scene folder");
  }
  std::sort(scenes.begin(), scenes.end());
  scenes.erase(std::unique(scenes.begin(), scenes.end()), scenes.end());
  return scenes;
}

fs::path scanNetMeshPath(const fs::path& folder, const std::string& scene, ScanNetMesh mesh) {
  return folder / (scene + (mesh == ScanNetMesh::Clean2 ? "_vh_clean_2.ply" : "_vh_clean.ply"));
}

namespace {
std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return {};
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}
}  // namespace

SceneMeta parseSceneMeta(const std::string& raw, const std::string& name) {
  SceneMeta meta;
  // A UTF-8 byte-order mark (an editor's) would make the first key "\xEF\xBB\xBFaxisAlignment".
  const std::string_view bom = "\xEF\xBB\xBF";
  const std::string text = raw.compare(0, bom.size(), bom) == 0 ? raw.substr(bom.size()) : raw;
  std::istringstream in(text);
  std::string line;
  int lineNo = 0, alignmentLine = 0;
  while (std::getline(in, line)) {
    ++lineNo;
    const auto eq = line.find('=');
    if (eq == std::string::npos) continue;  // ScanNet files only hold key = value lines
    const std::string key = trim(line.substr(0, eq));
    const std::string value = trim(line.substr(eq + 1));
    meta.values[key] = value;
    if (key == "sceneType") meta.sceneType = value;
    if (key != "axisAlignment") continue;
    const std::string where = name + ":" + std::to_string(lineNo) + ": axisAlignment: ";
    // Two alignments cannot both hold; taking the last one silently would misplace the scene.
    if (meta.axisAlignment)
      throw Error(where + "given a second time (first on line " + std::to_string(alignmentLine) +
                  "); a scene has one alignment");
    alignmentLine = lineNo;
    std::istringstream numbers(value);
    std::vector<double> m;
    std::string token;
    while (numbers >> token) {
      char* end = nullptr;
      const double v = std::strtod(token.c_str(), &end);
      if (end != token.c_str() + token.size() || !std::isfinite(v))
        throw Error(where + "'" + token + "' is not a finite number");
      m.push_back(v);
    }
    if (m.size() != 16)
      throw Error(where + "expected 16 numbers (a row-major 4x4 matrix), found " + std::to_string(m.size()));
    Mat4d a;
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) a(r, c) = m[r * 4 + c];
    if (std::abs(a(3, 0)) > 1e-9 || std::abs(a(3, 1)) > 1e-9 || std::abs(a(3, 2)) > 1e-9 ||
        std::abs(a(3, 3) - 1) > 1e-9)
      throw Error(where + "the last row must be 0 0 0 1");
    // ScanNet's alignments turn and move a scene; a scale, a shear, a mirror or a singular matrix
    // would change its size or shape (a singular one collapses it to a plane or a point).
    const Eigen::Matrix3d r = a.topLeftCorner<3, 3>();
    const double det = r.determinant(), off = (r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
    if (off > 1e-3 || det < 0) {
      char detail[160];
      std::snprintf(detail, sizeof detail, "determinant %.4g, columns %.4g, %.4g and %.4g long", det, r.col(0).norm(),
                    r.col(1).norm(), r.col(2).norm());
      throw Error(where + "its 3x3 part is not a rotation (" + detail +
                  "): a scale, a shear, a mirror or a singular matrix would change the scene's shape");
    }
    meta.axisAlignment = a;
  }
  return meta;
}

SceneMeta readSceneMeta(const fs::path& path) { return parseSceneMeta(readFile(path), path.string()); }

std::string formatSceneMeta(const SceneMeta& meta) {
  std::ostringstream out;
  out.precision(17);
  if (meta.axisAlignment) {
    out << "axisAlignment =";
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) out << ' ' << (*meta.axisAlignment)(r, c) + 0.0;  // + 0.0 turns -0 into 0
    out << '\n';
  }
  for (const auto& [key, value] : meta.values)
    if (key != "axisAlignment") out << key << " = " << value << '\n';
  if (!meta.sceneType.empty() && !meta.values.count("sceneType")) out << "sceneType = " << meta.sceneType << '\n';
  return out.str();
}

}  // namespace aff
