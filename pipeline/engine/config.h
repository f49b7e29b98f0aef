// The pipeline config: `version: 1`, `run:` (output, seed, threads) and `stages:` (tag, type, inputs,
// options). Loading checks the file's structure; stage-specific options are checked by the planner
// (runner.h) against each stage type's declared options, so that every error is found before any
// stage runs.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "pipeline/engine/config_node.h"

namespace aff {

/// `run:` settings.
struct RunSettings {
  std::string output = "out/run";  // folder for every stage's outputs, the manifest and run.json
  std::uint64_t seed = 0;          // base seed of every random choice; same seed, same bytes
  int threads = 0;                 // worker threads; 0 = all cores
  SourceLoc outputLoc, seedLoc, threadsLoc;
};

/// One entry of `stages:`.
struct StageEntry {
  std::string tag;
  std::string type;
  std::vector<std::string> inputs;  // tags of upstream stages
  bool inputsGiven = false;         // false: the previous stage (if any) is the input
  ConfigNode options;               // the raw `options:` map (null if absent)
  SourceLoc loc, tagLoc, typeLoc, inputsLoc, optionsLoc;
  std::vector<SourceLoc> inputLocs;
};

struct PipelineConfig {
  std::string file;  // as given on the command line
  RunSettings run;
  std::vector<StageEntry> stages;
  /// Structural problems found while loading; makePlan reports them together with the option
  /// errors it finds, so that one run of the checker lists everything.
  std::vector<Diagnostic> problems;
};

/// An override given on the command line: `stages.TAG.options.KEY=VALUE` or `run.KEY=VALUE`.
struct ConfigOverride {
  std::string path;
  std::string value;  // YAML text: `0.02`, `[a, b]`, `true`
};

/// Parses `text` as YAML into a ConfigNode tree; `file` names it in locations. Throws ConfigError.
ConfigNode parseYaml(const std::string& text, const std::string& file);

/// Reads and parses a YAML file that must be a map (a config, an object, a pair). Throws ConfigError
/// "<file>: error: cannot read the <what> file: <reason>", or one naming the YAML error or the
/// document's kind.
ConfigNode loadYamlMap(const std::filesystem::path& file, const std::string& what);

/// Loads and structurally checks a config, after applying `overrides`. Problems go into
/// `problems`; ConfigError is thrown only when nothing more can be checked (unreadable file, YAML
/// syntax error, a document that is not a map).
PipelineConfig loadConfig(const std::filesystem::path& path, const std::vector<ConfigOverride>& overrides = {});
PipelineConfig parseConfig(const std::string& text, const std::string& file,
                           const std::vector<ConfigOverride>& overrides = {});

/// Parses "PATH=VALUE"; throws aff::Error when there is no '='.
ConfigOverride parseOverride(const std::string& text);

}  // namespace aff
