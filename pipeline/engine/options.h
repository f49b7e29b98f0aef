// Stage options, declared once per stage type: name, type, default, help and constraint. The same
// table parses and validates the YAML, fills the stage's members, prints `--help-stage`, and gives the
// resolved values that are hashed into the manifest and recorded in run.json.
//
// An algorithm's option struct (TrainOptions, ScoreOptions) binds its own fields: its declare()
// adds each field with the field's initialiser as the default, so a default is written once, in the
// struct, and its check() tests the values against the same declared constraints (checkValues), so
// code that fills the struct by hand gets the stage's own messages.
#pragma once

#include <cstdint>
#include <deque>
#include <functional>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "pipeline/engine/config_node.h"

namespace aff {

enum class OptionType { Bool, Int, Double, String, StringList, DoubleList, Node };

/// The name of a type as --help-stage and the stage reference print it ("list of numbers").
const char* optionTypeName(OptionType type);

/// One declared option, bound to a member of the stage. Constraints chain:
/// `options.add("voxel_size", &voxel_, 0.01, "...").greaterThan(0).atMost(1);`
class OptionSpec {
 public:
  using Target = std::variant<bool*, std::int64_t*, double*, std::string*, std::vector<std::string>*,
                              std::vector<double>*, int*, std::size_t*, ConfigNode*>;
  OptionSpec(std::string name, Target target, std::string help);

  /// Inclusive or exclusive numeric bounds (Int, Double, DoubleList elements).
  OptionSpec& atLeast(double v);
  OptionSpec& greaterThan(double v);
  OptionSpec& atMost(double v);
  OptionSpec& lessThan(double v);
  /// The value must be one of these strings (String, StringList elements).
  OptionSpec& oneOf(std::vector<std::string> choices);
  /// A list must hold from `min` to `max` values (DoubleList, StringList).
  OptionSpec& sizeBetween(std::size_t min, std::size_t max);
  /// Numbers must be whole (Double, DoubleList): a colour channel, a count written in a list.
  OptionSpec& wholeNumbers();
  /// What a Node option takes, for messages and help ("a CSG node"); its value is checked by the
  /// code that reads it.
  OptionSpec& describedAs(std::string allowed);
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
  /// Why the current value breaks the declared constraints, or nothing when it keeps them.
  std::optional<std::string> validate() const;

 private:
  std::optional<std::string> checkNumber(double v) const;
  std::optional<std::string> checkChoice(const std::string& v) const;
  std::optional<std::string> checkSize(const ConfigNode& node, std::size_t n) const;

  std::string name_;
  Target target_;
  std::string help_;
  std::string defaultText_;
  std::variant<bool, std::int64_t, double, std::string, std::vector<std::string>, std::vector<double>, int, std::size_t,
               ConfigNode>
      default_;
  std::optional<double> min_, max_;
  bool minExclusive_ = false, maxExclusive_ = false;
  std::vector<std::string> choices_;
  std::optional<std::pair<std::size_t, std::size_t>> size_;
  bool whole_ = false;
  std::string describedAs_;
  bool required_ = false;
  bool nonEmpty_ = false;
  bool selectsItems_ = false;
};

/// Where each option's value came from, for later checks that must point into the file.
struct OptionOrigin {
  std::string name;
  SourceLoc loc;
  bool given = false;  // false: the default was used
  bool valid = true;   // false: the given value was refused (the default stands)
};

/// The options of one stage instance.
class OptionTable {
 public:
  OptionTable() = default;
  // Specs and choice bindings point into the table and the bound object: never copied.
  OptionTable(const OptionTable&) = delete;
  OptionTable& operator=(const OptionTable&) = delete;

  /// Declares an option bound to `*target` with its default; returns the spec for constraints.
  OptionSpec& add(const std::string& name, bool* target, bool def, const std::string& help);
  OptionSpec& add(const std::string& name, std::int64_t* target, std::int64_t def, const std::string& help);
  OptionSpec& add(const std::string& name, double* target, double def, const std::string& help);
  OptionSpec& add(const std::string& name, std::string* target, const std::string& def, const std::string& help);
  OptionSpec& add(const std::string& name, std::vector<std::string>* target, std::vector<std::string> def,
                  const std::string& help);
  OptionSpec& add(const std::string& name, std::vector<double>* target, std::vector<double> def,
                  const std::string& help);
  OptionSpec& add(const std::string& name, int* target, int def, const std::string& help);
  OptionSpec& add(const std::string& name, std::size_t* target, std::size_t def, const std::string& help);
  /// A value of any form (a nested map, a CSG tree), kept as it is written for the caller to read;
  /// null when absent.
  OptionSpec& add(const std::string& name, ConfigNode* target, const std::string& help);
  /// Declares an option whose default is the target's current value (an option struct's initialiser).
  template <class T>
  OptionSpec& bind(const std::string& name, T* target, const std::string& help) {
    return add(name, target, T(*target), help);
  }
  /// Declares a string option whose values stand for the given values of `*target` (an enum, or a
  /// bool with two named settings); the default is the name of the target's current value.
  template <class E>
  OptionSpec& bindChoice(const std::string& name, E* target, std::vector<std::pair<std::string, E>> choices,
                         const std::string& help) {
    std::vector<std::string> names;
    std::string def;
    for (const auto& [text, value] : choices) {
      names.push_back(text);
      if (value == *target && def.empty()) def = text;
    }
    std::string* text = &choiceText_.emplace_back();
    choiceCommits_.push_back([target, text, choices = std::move(choices)] {
      for (const auto& [name, value] : choices)
        if (name == *text) *target = value;
    });
    return add(name, text, def, help).oneOf(std::move(names));
  }

  /// Fills every target from `options` (a map, or null for all defaults). Errors are reported into
  /// `diag` as "<context>: <path>.<key>: <problem> (allowed: ...)": `context` names the stage or file
  /// ("stage 'read' (readers.scannet)", "pair 'Place-mug'"), `path` the map's place in it
  /// ("options", "pose", or empty for a file's top level) and `noun` what its keys are ("option",
  /// "key"). `mapLoc` locates errors about the map as a whole (a missing required option).
  void apply(const ConfigNode& options, const SourceLoc& mapLoc, const std::string& context, Diagnostics& diag,
             const std::string& path = "options", const std::string& noun = "option");

  const std::deque<OptionSpec>& specs() const { return specs_; }
  const OptionSpec* find(const std::string& name) const;
  /// Where option `name` was set (its value's location) or, if defaulted, the options map's location.
  SourceLoc locationOf(const std::string& name) const;
  bool given(const std::string& name) const;
  /// False if option `name` was given a value that was refused (its default stands instead).
  bool valid(const std::string& name) const;
  /// The resolved values as a JSON object text, keys sorted, kept in run.json.
  std::string resolvedJson() const;
  /// The same without item-selection options: what the stage key hashes.
  std::string keyJson() const;
  /// The option reference printed by `run_pipeline --help-stage TYPE`.
  std::string helpText() const;
  /// Throws aff::Error "<context>: <option>: <problem> (allowed: ...)" for the first option whose
  /// current value breaks its declared constraints: the check() of a bound option struct.
  void checkValues(const std::string& context) const;

 private:
  OptionSpec& push(OptionSpec spec, std::string defaultText);
  std::deque<OptionSpec> specs_;  // deque: add() returns references that must stay valid
  std::vector<OptionOrigin> origins_;
  std::deque<std::string> choiceText_;                // the text of each bindChoice option
  std::vector<std::function<void()>> choiceCommits_;  // text -> bound value, after apply()
};

/// The check() of an option struct with a declare(OptionTable&): its values against the
/// constraints declare() states. Throws aff::Error "<context>: <option>: <problem> (allowed: ...)".
template <class Options>
void checkBoundOptions(const Options& values, const std::string& context) {
  Options bound;
  OptionTable table;
  bound.declare(table);
  bound = values;  // the table points at bound's fields, which now hold these values
  table.checkValues(context);
}

}  // namespace aff
