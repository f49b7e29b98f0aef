// run_pipeline: the command-line front door. Parses the command line, loads and checks the config
// (every error at once, before anything runs), then plans and runs the stages.
#include <CLI/CLI.hpp>

#include <csignal>
#include <filesystem>
#include <iostream>

#include "pipeline/app/versions.h"
#include "pipeline/engine/log.h"
#include "pipeline/engine/runner.h"
#include "pipeline/io/vdb_store.h"
#include "stages/builtin.h"

namespace {

// Splits "a,b" and repeated flags into one set.
std::set<std::string> tagSet(const std::vector<std::string>& values) {
  std::set<std::string> out;
  for (const auto& v : values) {
    std::size_t start = 0;
    while (start <= v.size()) {
      const auto comma = v.find(',', start);
      const std::string part = v.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
      if (!part.empty()) out.insert(part);
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
  }
  return out;
}

aff::Shard parseShard(const std::string& text) {
  const auto slash = text.find('/');
  aff::Shard s{-1, 0};
  try {
    if (slash == std::string::npos) throw std::invalid_argument("no slash");
    std::size_t used = 0;
    s.index = std::stoi(text.substr(0, slash), &used);
    if (used != slash) throw std::invalid_argument("index");
    const std::string n = text.substr(slash + 1);
    s.count = std::stoi(n, &used);
    if (used != n.size()) throw std::invalid_argument("count");
  } catch (const std::exception&) {
    throw aff::Error("--shard: '" + text + "' is not allowed (allowed: I/N with N >= 1 and 0 <= I < N, e.g. 0/4)");
  }
  if (s.count < 1 || s.index < 0 || s.index >= s.count)
    throw aff::Error("--shard: '" + text + "' is not allowed (allowed: I/N with N >= 1 and 0 <= I < N, e.g. 0/4)");
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  // A file-size limit (ulimit -f) sends SIGXFSZ, whose default action kills the process with no
  // message; ignored, the write fails with EFBIG and the scene fails with "disk full or a file-size
  // limit?" like any failed write, its temporaries removed.
  std::signal(SIGXFSZ, SIG_IGN);
  CLI::App app{"run_pipeline: one-shot multiple-affordance detection over ScanNet scenes"};
  std::string configPath;
  bool dryRun = false, listStages = false, showVersion = false;
  std::string helpStage, shardText, logLevel = "info";
  std::vector<std::string> only, force, sets;
  int threads = -1, merge = 0;
  app.add_option("config", configPath, "Pipeline config (YAML)");
  app.add_flag("--dry-run", dryRun, "Check the config and print the plan; run nothing");
  app.add_option("--only", only, "Run only these stages (tags; repeat or separate with commas)")
      ->allow_extra_args(false);
  auto* forceOption = app.add_option("--force", force, "Redo all stages, or only the given tags, ignoring the manifest")
                          ->expected(0, 1)
                          ->allow_extra_args(false);
  app.add_option("--threads", threads, "Worker threads (0 = all cores); overrides run.threads")
      ->check(CLI::Range(0, 4096));
  app.add_option("--set", sets, "Override a config value: stages.TAG.options.KEY=VALUE or run.KEY=VALUE (repeatable)")
      ->allow_extra_args(false);
  app.add_option("--shard", shardText, "Process only shard I of N of the scenes (0-based I/N)");
  app.add_option("--merge", merge,
                 "After N shards (--shard I/N) have finished: take their results and run the stages that need "
                 "every scene")
      ->check(CLI::Range(2, 100000));
  app.add_flag("--list-stages", listStages, "List the stage types");
  app.add_option("--help-stage", helpStage, "Print the options of a stage type");
  bool stageReference = false;
  app.add_flag("--stage-reference", stageReference, "Print every stage type's options as Markdown (docs/stages.md)");
  app.add_option("--log-level", logLevel, "debug, info, warn, error or off");
  app.add_flag("--version", showVersion, "Print versions of the program and its libraries");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // CLI11 prints the message (or the help, status 0); its own codes (105, 109, ...) stay inside:
    // every usage error is status 1, as for config errors.
    return app.exit(e) == 0 ? 0 : aff::kExitConfigError;
  }

  // `--force config.yaml` would take the config as the tag: a value naming an existing file, with no
  // config given, is the config.
  std::error_code ec;
  if (configPath.empty() && force.size() == 1 && std::filesystem::is_regular_file(force[0], ec)) {
    configPath = force[0];
    force.clear();
  }

  aff::StageRegistry registry;
  aff::registerBuiltinStages(registry);

  if (showVersion) {
    std::cout << "run_pipeline " << AFF_VERSION << " (git " << aff::gitRevision() << ")\n";
    for (const auto& [name, version] : aff::libraryVersions()) std::cout << "  " << name << " " << version << "\n";
    return 0;
  }
  if (listStages) {
    for (const auto* info : registry.all()) std::cout << info->type << "  " << info->summary << "\n";
    return 0;
  }
  if (stageReference) {
    std::cout << aff::stageReferenceMarkdown(registry);
    return 0;
  }
  if (!helpStage.empty()) {
    const aff::StageInfo* info = registry.find(helpStage);
    if (!info) {
      std::cerr << "error: --help-stage: '" << helpStage
                << "' is not a stage type (allowed: " << aff::joinList(registry.names()) << ")\n";
      return aff::kExitConfigError;
    }
    std::cout << aff::stageHelp(*info);
    return 0;
  }
  if (configPath.empty()) {
    std::cerr << "error: no config given\n" << app.help();
    return aff::kExitConfigError;
  }
  if (std::filesystem::is_directory(configPath, ec)) {
    std::cerr << configPath << ": error: is a folder, not a config file (give the YAML file, e.g. "
              << (std::filesystem::path(configPath) / "demo.yaml").string() << ")\n";
    return aff::kExitConfigError;
  }

  bool running = false;  // errors after this point are run failures, not config errors
  try {
    aff::log::setLevel(aff::log::parseLevel(logLevel));
    std::vector<aff::ConfigOverride> overrides;
    for (const auto& s : sets) overrides.push_back(aff::parseOverride(s));
    aff::RunOptions options;
    options.only = tagSet(only);
    options.force = tagSet(force);
    // A bare --force (CLI11 may hand it over as one empty value) redoes every stage.
    options.forceAll = forceOption->count() > 0 && options.force.empty();
    options.threads = threads;
    if (!shardText.empty()) options.shard = parseShard(shardText);
    options.merge = merge;
    for (int i = 0; i < argc; ++i) options.commandLine += (i ? " " : "") + std::string(argv[i]);
    options.libraries = aff::libraryVersions();
    options.gitRevision = aff::gitRevision();

    aff::Plan plan = aff::makePlan(aff::loadConfig(configPath, overrides), registry);
    aff::checkRunOptions(plan, options);
    if (dryRun) {
      std::cout << aff::describePlan(plan);
      return 0;
    }
    aff::initializeVdb();
    running = true;
    return aff::runPlan(plan, options);
  } catch (const aff::ConfigError& e) {
    std::cerr << e.what() << "\n";
    return aff::kExitConfigError;
  } catch (const aff::Error& e) {
    std::cerr << "error: " << e.what() << "\n";
    return running ? aff::kExitStageFailed : aff::kExitConfigError;
  } catch (const std::exception& e) {
    std::cerr << "error: internal error: " << e.what() << "\n";
    return aff::kExitStageFailed;
  } catch (...) {
    std::cerr << "error: internal error (unknown exception)\n";
    return aff::kExitStageFailed;
  }
}
