// Stage options, declared once per stage type: name, type, default, help and constraint. The same
// table parses and validates the YAML, fills the stage's members, prints `--help-stage`, and gives the
// resolved values that are hashed into the manifest and recorded in run.json.
#pragma once

#include <cstdint>
#include <deque>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "pipeline/engine/config_node.h"

namespace aff {

enum class OptionType { Bool, Int, Double, String, StringList, DoubleList };

/// One declared option, bound to a member of the stage. Constraints chain:
/// `options.add("voxel_size", &voxel_, 0.01, "...").greaterThan(0).atMost(1);`
class OptionSpec {
 public:
  using Target =
      std::variant<bool*, std::int64_t*, double*, std::string*, std::vector<std::string>*, std::vector<double>*>;
  OptionSpec(std::string name, Target target, std::string help);

  /// Inclusive or exclusive numeric bounds (Int, Double, DoubleList elements).
  OptionSpec& atLeast(double v);
  OptionSpec& greaterThan(double v);
  OptionSpec& atMost(double v);
  OptionSpec& lessThan(double v);
  /// The value must be one of these strings (String, StringList elements).
  OptionSpec& oneOf(std::vector<std::string> choices);
  /// The option must be given (no usable default).
  OptionSpec& required();
  /// A string or list option that must not be empty.
  OptionSpec& nonEmpty();
  /// The option only chooses which items to process (a scene list, a count): it is left out of the
  /// stage key, so adding a scene does not redo the others.
  OptionSpec& selectsItems();
  bool isItemSelection() const { return selectsItems_; }

  const std::string& name() const { return name_; }
  const std::string& help() const { return help_; }
  OptionType type() const;
  bool isRequired() const { return required_; }
  /// "a number > 0 and <= 1", "one of: clean_2, clean", "a list of strings".
  std::string allowed() const;
  /// The default as YAML text.
  const std::string& defaultText() const { return defaultText_; }

  // Used by OptionTable.
  void setDefaultText(std::string text) { defaultText_ = std::move(text); }
  void resetToDefault() const;
  void captureDefault();
  /// Parses `node` into the target; on failure returns the reason (without location).
  std::optional<std::string> assign(const ConfigNode& node) const;
  /// For a value not among the choices, the closest choice ("" if none is close).
  std::string hint(const ConfigNode& node) const;
  /// The current value as compact JSON text.
  std::string valueJson() const;

 private:
  std::optional<std::string> checkNumber(double v) const;
  std::optional<std::string> checkChoice(const std::string& v) const;

  std::string name_;
  Target target_;
  std::string help_;
  std::string defaultText_;
  std::variant<bool, std::int64_t, double, std::string, std::vector<std::string>, std::vector<double>> default_;
  std::optional<double> min_, max_;
  bool minExclusive_ = false, maxExclusive_ = false;
  std::vector<std::string> choices_;
  bool required_ = false;
  bool nonEmpty_ = false;
  bool selectsItems_ = false;
};

/// Where each option's value came from, for later checks that must point into the file.
struct OptionOrigin {
  std::string name;
  SourceLoc loc;
  bool given = false;  // false: the default was used
};

/// The options of one stage instance.
class OptionTable {
 public:
  /// Declares an option bound to `*target` with its default; returns the spec for constraints.
  OptionSpec& add(const std::string& name, bool* target, bool def, const std::string& help);
  OptionSpec& add(const std::string& name, std::int64_t* target, std::int64_t def, const std::string& help);
  OptionSpec& add(const std::string& name, double* target, double def, const std::string& help);
  OptionSpec& add(const std::string& name, std::string* target, const std::string& def, const std::string& help);
  OptionSpec& add(const std::string& name, std::vector<std::string>* target, std::vector<std::string> def,
                  const std::string& help);
  OptionSpec& add(const std::string& name, std::vector<double>* target, std::vector<double> def,
                  const std::string& help);

  /// Fills every target from `options` (a map, or null for all defaults). Errors are reported into
  /// `diag` prefixed with `context` ("stage 'read' (readers.scannet)"); `mapLoc` locates errors
  /// about the map as a whole (a missing required option).
  void apply(const ConfigNode& options, const SourceLoc& mapLoc, const std::string& context, Diagnostics& diag);

  const std::deque<OptionSpec>& specs() const { return specs_; }
  const OptionSpec* find(const std::string& name) const;
  /// Where option `name` was set (its value's location) or, if defaulted, the options map's location.
  SourceLoc locationOf(const std::string& name) const;
  bool given(const std::string& name) const;
  /// The resolved values as a JSON object text, keys sorted, kept in run.json.
  std::string resolvedJson() const;
  /// The same without item-selection options: what the stage key hashes.
  std::string keyJson() const;
  /// The option reference printed by `run_pipeline --help-stage TYPE`.
  std::string helpText() const;

 private:
  OptionSpec& push(OptionSpec spec, std::string defaultText);
  std::deque<OptionSpec> specs_;  // deque: add() returns references that must stay valid
  std::vector<OptionOrigin> origins_;
};

}  // namespace aff
