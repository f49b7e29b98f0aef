// The stage model. A stage type is one class derived from Stage that implements three private
// hooks: declareOptions (its option table), checkOptions (cross-option checks, before anything runs)
// and process (the work). The base class owns the tag, logging with the tag as prefix, timing and
// error context; StageContext gives process() its folder, inputs, seed, shard and the per-item
// skip-if-unchanged bookkeeping.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "pipeline/core/hash.h"
#include "pipeline/engine/manifest.h"
#include "pipeline/engine/options.h"

namespace aff {

/// `--shard I/N`: this process handles the items i with i % N == I.
struct Shard {
  int index = 0;
  int count = 1;
  bool includes(std::size_t i) const { return int(i % std::size_t(count)) == index; }
  std::string str() const { return std::to_string(index) + "/" + std::to_string(count); }
};

/// Cross-option checks of one stage, reported with the option's file:line:col.
class StageCheck {
 public:
  StageCheck(const std::string& context, const OptionTable& options, const SourceLoc& stageLoc,
             std::vector<std::string> inputTypes, Diagnostics& diag)
      : context_(context), options_(options), stageLoc_(stageLoc), inputTypes_(std::move(inputTypes)), diag_(diag) {}

  /// Reports a problem with option `option`; `message` should name the values involved.
  void error(const std::string& option, const std::string& message);
  /// Reports a problem with the stage's inputs.
  void inputError(const std::string& message);
  /// The types of the stages this one reads from, in order.
  const std::vector<std::string>& inputTypes() const { return inputTypes_; }
  /// Checks the inputs against `exactlyOne` (types that must each be given once) and `optional`
  /// (types that may be given any number of times): reports "a T stage is not an input of
  /// `stageType` (allowed: ...)" and "needs exactly one T input (got n)".
  void requireInputs(const std::string& stageType, const std::vector<std::string>& exactlyOne,
                     const std::vector<std::string>& optional = {});
  bool given(const std::string& option) const { return options_.given(option); }

 private:
  const std::string& context_;
  const OptionTable& options_;
  SourceLoc stageLoc_;
  std::vector<std::string> inputTypes_;
  Diagnostics& diag_;
};

class Manifest;

/// What process() may use. Thread-safe: items may be processed in parallel.
class StageContext {
 public:
  struct Settings {
    std::string tag;
    std::string type;
    std::filesystem::path runDir;  // the run's output folder
    std::uint64_t seed = 0;
    int threads = 1;
    Shard shard;
    bool force = false;    // ignore the manifest: redo every item
    std::string stageKey;  // hash of type, options and seed
    std::vector<StageResult> inputs;
    bool inputsSharded = false;  // an input stage already kept only this shard's scenes
  };
  StageContext(Settings settings, Manifest& manifest);

  const std::string& tag() const { return s_.tag; }
  /// `<output>/<tag>/`, created before process() runs.
  std::filesystem::path dir() const { return s_.runDir / s_.tag; }
  const std::filesystem::path& runDir() const { return s_.runDir; }
  std::uint64_t seed() const { return s_.seed; }
  int threads() const { return s_.threads; }
  const Shard& shard() const { return s_.shard; }
  const std::vector<StageResult>& inputs() const { return s_.inputs; }
  /// The first input of stage type `type`. Throws aff::Error when there is none (checkOptions
  /// should have said so before the run).
  const StageResult& inputOfType(const std::string& type) const;
  /// The absolute (or working-directory relative) path of a file recorded by an upstream stage.
  std::filesystem::path resolve(const FileRecord& file) const { return s_.runDir / file.path; }

  /// The part of `items` (in a fixed order) this process handles under --shard I/N: every N-th, or all
  /// of them when an input stage has already kept only this shard's scenes.
  template <class T>
  std::vector<T> shardOf(std::vector<T> items) const {
    if (s_.shard.count <= 1 || s_.inputsSharded) return items;
    std::vector<T> mine;
    for (std::size_t i = 0; i < items.size(); ++i)
      if (s_.shard.includes(i)) mine.push_back(std::move(items[i]));
    return mine;
  }

  /// A hasher already holding the stage key and the item name; add the item's inputs and call hex().
  Hasher keyFor(const std::string& item) const;

  /// True if `item` was produced before with the same key and its files are intact: the record is
  /// kept and "unchanged, skipped" is logged. Always false under --force.
  bool reuse(const std::string& item, const std::string& key);
  /// Records `item` as done with its files (role, path); hashes each file.
  void done(const std::string& item, const std::string& key,
            const std::vector<std::pair<std::string, std::filesystem::path>>& files);
  /// Records `item` as failed; the stage goes on with the next item.
  void fail(const std::string& item, const std::string& message);
  /// Runs `work` for `item`, recording any exception as the item's failure (aff::Error with its
  /// message, anything else as an internal error), so one bad item never stops the others.
  void guard(const std::string& item, const std::function<void()>& work);

  /// The items recorded by this run so far, sorted by name.
  std::vector<ItemRecord> items() const;
  std::size_t countWith(ItemStatus status) const;

 private:
  Settings s_;
  Manifest& manifest_;
  mutable std::mutex mutex_;
  std::map<std::string, ItemRecord> items_;
};

/// Base class of every stage type.
class Stage {
 public:
  virtual ~Stage() = default;

  // Called by the planner and runner, in this order.
  void bind(std::string tag, std::string type);
  void declare() { declareOptions(options_); }
  OptionTable& options() { return options_; }
  const OptionTable& options() const { return options_; }
  void check(StageCheck& check) { checkOptions(check); }
  /// Runs process(); aff::Error from it fails the stage with the tag as context.
  void execute(StageContext& ctx);

  const std::string& tag() const { return tag_; }
  const std::string& type() const { return type_; }
  /// "stage 'read' (readers.scannet)", the prefix of this stage's config errors.
  std::string context() const { return "stage '" + tag_ + "' (" + type_ + ")"; }

 protected:
  void info(const std::string& message) const;
  void warn(const std::string& message) const;
  void debug(const std::string& message) const;

 private:
  virtual void declareOptions(OptionTable& options) = 0;
  virtual void checkOptions(StageCheck& check) {}
  virtual void process(StageContext& ctx) = 0;

  std::string tag_;
  std::string type_;
  OptionTable options_;
};

/// How the registry knows a stage type.
struct StageInfo {
  std::string type;             // registered name, "readers.scannet"
  std::string summary;          // one line for --list-stages
  bool iteratesScenes = false;  // takes part in --shard
  int version = 1;              // bump when the stage's outputs change for the same options: forces a redo
  std::function<std::unique_ptr<Stage>()> create;
};

}  // namespace aff
