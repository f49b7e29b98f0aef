#include "pipeline/io/verdicts_csv.h"

#include <map>
#include <sstream>

#include "pipeline/core/error.h"
#include "pipeline/io/atomic_file.h"

namespace aff {
namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::size_t begin = 0;
  for (;;) {
    const std::size_t comma = line.find(',', begin);
    out.push_back(line.substr(begin, comma == std::string::npos ? std::string::npos : comma - begin));
    if (comma == std::string::npos) return out;
    begin = comma + 1;
  }
}

}  // namespace

std::vector<JudgedRow> readVerdictsCsv(const std::filesystem::path& path) {
  std::istringstream in(readFile(path));
  std::string line;
  if (!std::getline(in, line)) throw Error(path.string() + ": empty (expected the oracle's header line)");
  const std::vector<std::string> header = split(line);
  std::map<std::string, std::size_t> column;
  for (std::size_t i = 0; i < header.size(); ++i) column[header[i]] = i;
  for (const char* name : {"scene", "test_point", "pair", "category", "orientation", "score", "valid", "reason",
                           "inside", "outlet_sectors", "lands_on"})
    if (!column.count(name)) throw Error(path.string() + ": no column '" + name + "'");
  std::vector<JudgedRow> rows;
  for (std::size_t number = 2; std::getline(in, line); ++number) {
    const std::vector<std::string> f = split(line);
    const std::string where = path.string() + ":" + std::to_string(number);
    if (f.size() != header.size())
      throw Error(where + ": " + std::to_string(f.size()) + " fields, the header has " + std::to_string(header.size()));
    JudgedRow r;
    try {
      r.scene = f[column["scene"]];
      r.testPoint = std::stoull(f[column["test_point"]]);
      r.pair = f[column["pair"]];
      r.category = f[column["category"]];
      r.orientation = std::stoi(f[column["orientation"]]);
      r.score = std::stod(f[column["score"]]);
      r.valid = f[column["valid"]] == "1";
    } catch (const std::exception&) {
      throw Error(where + ": a number column does not hold a number");
    }
    r.reason = f[column["reason"]];
    for (std::size_t k = column["inside"]; k <= column["outlet_sectors"]; ++k)
      r.measures += (r.measures.empty() ? "" : " ") + header[k] + " " + f[k];
    r.landsOn = f[column["lands_on"]];
    rows.push_back(std::move(r));
  }
  return rows;
}

}  // namespace aff
