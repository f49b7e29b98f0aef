#include "stages/report/report_stage.h"

#include <algorithm>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>

#include "pipeline/core/error.h"
#include "pipeline/core/hash.h"
#include "pipeline/io/atomic_file.h"
#include "pipeline/io/prediction_summary_json.h"
#include "pipeline/io/process.h"
#include "pipeline/io/render_summary_json.h"
#include "stages/report/figures_script.h"

namespace aff {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const char* kEvaluateStage = "evaluate.affordances";
const char* kAgglomerateStage = "agglomerate.descriptors";
const char* kPredictStage = "predict.affordances";
const char* kRenderScenesStage = "render.scenes";
const char* kRenderPairsStage = "render.pairs";
const char* kRenderAuditStage = "render.audit";

json readJson(const fs::path& path) {
  try {
    return json::parse(readFile(path));
  } catch (const json::exception& e) {
    throw Error(path.string() + ": not valid JSON: " + e.what());
  }
}

// One predict.affordances stage as the figures need it: its mode and size, and its time per test point
// over every scene (from `<stage>/timings/<scene>.json`, when there).
json predictionEntry(const StageContext& ctx, const StageResult& in, Hasher& key) {
  json entry = {{"tag", in.tag}, {"mode", nullptr}, {"cell_size", nullptr}, {"ms_per_test_point", nullptr}};
  double seconds = 0, tests = 0;
  std::map<std::string, double> perPair;  // single mode: seconds per pair over every scene
  for (const auto& item : in.items) {
    const FileRecord* s = item.ok() ? item.file("summary") : nullptr;
    if (!s) continue;
    key.text(in.tag).text(item.name).text(s->hash);
    const PredictionSummary summary = readPredictionSummary(ctx.resolve(*s));
    entry["mode"] = summary.mode;
    entry["cell_size"] = summary.cellSize ? json(*summary.cellSize) : json();
    entry["normaliser"] = summary.normaliser;
    entry["kernel"] = summary.kernel;
    entry["pairs"] = summary.pairs;
    entry["keypoints"] = summary.keypoints;
    entry["centroids"] = summary.centroids;
    const fs::path timing = ctx.runDir() / in.tag / "timings" / (item.name + ".json");
    if (fs::exists(timing)) {
      key.text(hashFile(timing));  // the figures show them: new timings, new figures
      const json t = readJson(timing);
      if (t.contains("scoring_seconds") && t["scoring_seconds"].is_number()) {
        seconds += t["scoring_seconds"].get<double>();
        tests += double(summary.testPoints);
        if (t.contains("seconds_per_pair") && t["seconds_per_pair"].is_object())
          for (const auto& [pair, s] : t["seconds_per_pair"].items())
            if (s.is_number()) perPair[pair] += s.get<double>();
      }
    }
  }
  if (tests > 0) {
    entry["ms_per_test_point"] = 1e3 * seconds / tests;
    entry["test_points"] = tests;
    if (!perPair.empty()) entry["seconds_per_pair"] = perPair;
  }
  return entry;
}

// The files report.html refers to (src='...' and href='...'), relative to its folder.
std::vector<std::string> referencedFiles(const std::string& html) {
  std::vector<std::string> out;
  static const std::regex ref("(src|href)='([^']*)'");
  for (auto it = std::sregex_iterator(html.begin(), html.end(), ref); it != std::sregex_iterator(); ++it) {
    const std::string target = (*it)[2];
    if (target.rfind("http", 0) != 0 && target.rfind("#", 0) != 0) out.push_back(target);
  }
  return out;
}

std::string unescapeHtml(std::string s) {
  for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
           {"&#x27;", "'"}, {"&quot;", "\""}, {"&lt;", "<"}, {"&gt;", ">"}, {"&amp;", "&"}}) {
    for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
      s.replace(at, from.size(), to);
  }
  return s;
}

}  // namespace

StageInfo ReportStage::registration() {
  return {"report.figures",
          "Draws the paper's figures (7-10) and Table I from the run's recorded outputs (matplotlib) and writes a "
          "static report.html with the renders and the run's provenance",
          false, 1, [] { return std::make_unique<ReportStage>(); }};
}

void ReportStage::declareOptions(OptionTable& o) {
  o.add("python", &python_, "/usr/bin/python3",
        "The Python interpreter that runs the plotting script; it must import matplotlib (Debian's "
        "python3-matplotlib is for /usr/bin/python3).");
}

void ReportStage::checkOptions(StageCheck& check) {
  if (check.inputTypes().empty())
    check.inputError(std::string("needs at least one input (") + kEvaluateStage + ", " + kAgglomerateStage + ", " +
                     kPredictStage + ", " + kRenderScenesStage + ", " + kRenderPairsStage + " or " + kRenderAuditStage +
                     ")");
  check.requireInputs(
      "report.figures", {},
      {kEvaluateStage, kAgglomerateStage, kPredictStage, kRenderScenesStage, kRenderPairsStage, kRenderAuditStage});
}

namespace {

// What the figures script is given of the run's stages, each input's files hashed into the key.
struct ReportInputs {
  json evaluations = json::array(), agglomerations = json::array(), predictions = json::array(),
       sceneRenders = json::array(), pairRenders = json::array(), audits = json::array();
};

void addEvaluation(const StageContext& ctx, const StageResult& in, Hasher& key, ReportInputs& out) {
  for (const auto& item : in.items) {
    const FileRecord* fig9 = item.ok() ? item.file("fig9.csv") : nullptr;
    if (!fig9 || !item.file("summary")) continue;
    for (const auto& f : item.files) key.text(f.role).text(f.hash);
    const json summary = readJson(ctx.resolve(*item.file("summary")));
    out.evaluations.push_back({{"tag", in.tag},
                               {"dir", ctx.resolve(*fig9).parent_path().string()},
                               {"threshold", summary.value("threshold", 0.7)}});
  }
}

void addAgglomeration(const StageContext& ctx, const StageResult& in, Hasher& key, ReportInputs& out) {
  json summaries = json::array();
  for (const auto& item : in.items)
    if (const FileRecord* s = item.ok() ? item.file("summary") : nullptr) {
      key.text(s->hash);
      summaries.push_back({{"name", item.name}, {"file", ctx.resolve(*s).string()}});
    }
  out.agglomerations.push_back({{"tag", in.tag}, {"summaries", summaries}});
}

void addSceneRenders(const StageContext& ctx, const StageResult& in, Hasher& key, ReportInputs& out) {
  for (const auto& item : in.items) {
    const FileRecord* s = item.ok() ? item.file("summary") : nullptr;
    if (!s) continue;
    for (const auto& f : item.files) key.text(f.hash);
    const RenderSummary meta = readRenderSummary(ctx.resolve(*s));
    json images = json::array();
    for (const auto& image : meta.images)
      images.push_back({{"file", (ctx.resolve(*s).parent_path() / image.file).string()},
                        {"caption", image.caption},
                        {"view", image.view}});
    out.sceneRenders.push_back({{"tag", in.tag}, {"scene", item.name}, {"images", images}});
  }
}

void addAudit(const StageContext& ctx, const StageResult& in, Hasher& key, ReportInputs& out) {
  const ItemRecord* item = in.item("audit");
  const FileRecord* s = item && item->ok() ? item->file("summary") : nullptr;
  if (!s) return;
  for (const auto& f : item->files) key.text(f.hash);
  json meta = readJson(ctx.resolve(*s));
  for (auto& image : meta["images"])
    image["file"] = (ctx.resolve(*s).parent_path() / image.at("file").get<std::string>()).string();
  out.audits.push_back({{"tag", in.tag}, {"audit", meta}});
}

void addPairRenders(const StageContext& ctx, const StageResult& in, Hasher& key, ReportInputs& out) {
  json entry = {{"tag", in.tag}, {"montage", nullptr}};
  if (const ItemRecord* m = in.item("montage"); m && m->ok() && m->file("image")) {
    key.text(m->file("image")->hash);
    entry["montage"] = ctx.resolve(*m->file("image")).string();
  }
  out.pairRenders.push_back(entry);
}

ReportInputs gatherInputs(const StageContext& ctx, Hasher& key) {
  ReportInputs out;
  for (const auto& in : ctx.inputs()) {
    if (in.type == kEvaluateStage) addEvaluation(ctx, in, key, out);
    if (in.type == kAgglomerateStage) addAgglomeration(ctx, in, key, out);
    if (in.type == kPredictStage) out.predictions.push_back(predictionEntry(ctx, in, key));
    if (in.type == kRenderScenesStage) addSceneRenders(ctx, in, key, out);
    if (in.type == kRenderAuditStage) addAudit(ctx, in, key, out);
    if (in.type == kRenderPairsStage) addPairRenders(ctx, in, key, out);
  }
  return out;
}

// The provenance the page shows, less what changes every run (times): a new revision or config
// makes a new page.
void hashProvenance(const StageContext& ctx, Hasher& key) {
  const fs::path runJson = ctx.runDir() / "run.json";
  if (!fs::exists(runJson)) return;
  const json run = readJson(runJson);
  for (const char* field : {"git_revision", "resolved_config", "libraries", "config_file"})
    if (run.contains(field)) key.text(run[field].dump());
}

// Every file the page refers to exists and is not empty: its own files in the scratch folder
// (`own`), the renders where they are (below `dir`). Throws naming the first that is not.
void checkReferences(const std::string& page, const std::vector<std::string>& own, const fs::path& scratch,
                     const fs::path& dir) {
  for (const std::string& ref : referencedFiles(page)) {
    const std::string name = unescapeHtml(ref);
    const fs::path target = std::find(own.begin(), own.end(), name) != own.end() ? scratch / name : dir / name;
    std::error_code ec;
    if (!fs::is_regular_file(target, ec) || fs::file_size(target, ec) == 0)
      throw Error("report.html refers to " + ref + ", which is missing or empty");
  }
}

// Runs the figures script in `scratch` and checks what it made; returns the figures' files (relative
// to the report's folder).
std::vector<std::string> drawFigures(const std::string& python, const json& input, const fs::path& scratch,
                                     const fs::path& dir) {
  writeFileAtomic(scratch / "figures.py", kFiguresScript);
  writeFileAtomic(scratch / "figures_input.json", input.dump(2) + "\n");
  const fs::path log = dir / "figures.log";
  fs::remove(log);
  int status;
  try {
    status = runProcess({python, (scratch / "figures.py").string(), (scratch / "figures_input.json").string()}, log);
  } catch (const Error& e) {
    throw Error(std::string(e.what()) + " (options.python; install python3-matplotlib, scripts/setup.sh does)");
  }
  if (status != 0)
    throw Error("the plotting script failed (exit status " + std::to_string(status) + "; " + log.string() + "):\n" +
                tailOf(log, 12));
  // What it made, checked before anything moves.
  const json figures = readJson(scratch / "figures.json");
  std::vector<std::string> own;
  for (const auto& f : figures) own.push_back(f.at("file").get<std::string>());
  checkReferences(readFile(scratch / "report.html"), own, scratch, dir);
  return own;
}

// Moves the checked figures and the page from `scratch` into `dir`; returns them with their roles.
std::vector<std::pair<std::string, fs::path>> moveIntoPlace(json input, const std::vector<std::string>& figures,
                                                            const fs::path& scratch, const fs::path& dir) {
  std::vector<std::pair<std::string, fs::path>> files;
  for (const std::string& name : figures) {
    fs::create_directories((dir / name).parent_path());
    fs::rename(scratch / name, dir / name);
    files.push_back({name, dir / name});
  }
  input["report_dir"] = dir.string();
  writeFileAtomic(dir / "figures_input.json", input.dump(2) + "\n");
  writeFileAtomic(dir / "figures.py", kFiguresScript);
  fs::rename(scratch / "figures.json", dir / "figures.json");
  fs::rename(scratch / "report.html", dir / "report.html");
  fs::remove_all(scratch);
  files.push_back({"figures", dir / "figures.json"});
  files.push_back({"report", dir / "report.html"});
  files.push_back({"script", dir / "figures.py"});
  return files;
}

}  // namespace

void ReportStage::process(StageContext& ctx) {
  Hasher key = ctx.keyFor("report");
  key.text(kFiguresScript).text(python_);
  const ReportInputs inputs = gatherInputs(ctx, key);
  hashProvenance(ctx, key);
  const std::string itemKey = key.hex();
  if (ctx.reuse("report", itemKey)) return;
  ctx.guard("report", [&] {
    const fs::path dir = ctx.dir();
    // The script writes into a scratch folder; its files are moved into place only once all are there
    // and checked, so a failed or killed run never leaves a half-written report.
    const fs::path scratch = dir / temporaryName("report");
    fs::remove_all(scratch);
    fs::create_directories(scratch);
    json input = {{"run_dir", ctx.runDir().string()},   {"report_dir", scratch.string()},
                  {"link_dir", dir.string()},           {"run", (ctx.runDir() / "run.json").string()},
                  {"evaluations", inputs.evaluations},  {"agglomerations", inputs.agglomerations},
                  {"predictions", inputs.predictions},  {"scene_renders", inputs.sceneRenders},
                  {"pair_renders", inputs.pairRenders}, {"audits", inputs.audits}};
    try {
      const std::vector<std::string> figures = drawFigures(python_, input, scratch, dir);
      ctx.done("report", itemKey, moveIntoPlace(input, figures, scratch, dir));
      info("report.html with " + std::to_string(figures.size()) + " figures");
    } catch (...) {
      fs::remove_all(scratch);
      throw;
    }
  });
}

}  // namespace aff
