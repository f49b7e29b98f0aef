#include "pipeline/engine/config.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <functional>
#include <map>
#include <optional>

#include "pipeline/io/atomic_file.h"

namespace aff {

namespace {

// Tags name folders (and files such as .run-shard-I-of-N.lock beside them) and are addressed as
// stages.TAG.options.KEY: no dots or slashes, and short enough for any file system's names.
constexpr std::size_t kMaxTagLength = 100;

bool isStageTag(const std::string& tag) {
  if (tag.empty() || tag.size() > kMaxTagLength || tag[0] == '-') return false;
  return std::all_of(tag.begin(), tag.end(), [](char c) {
    return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
  });
}

SourceLoc locOf(const YAML::Mark& mark, const std::string& file) {
  if (mark.is_null()) return {file, 0, 0};
  return {file, mark.line + 1, mark.column + 1};
}

// Aliases can make a YAML document infinitely deep (`&a [*a]`) or exponentially large; configs never
// need more than this.
constexpr int kMaxDepth = 64;
constexpr std::size_t kMaxNodes = 1000000;

ConfigNode convert(const YAML::Node& node, const std::string& file, Diagnostics& diag, int depth, std::size_t& nodes) {
  ConfigNode out;
  out.loc = locOf(node.Mark(), file);
  if (depth > kMaxDepth || ++nodes > kMaxNodes) {
    if (diag.empty()) diag.error(out.loc, "the document nests too deeply or is too large (a recursive alias?)");
    return out;
  }
  switch (node.Type()) {
    case YAML::NodeType::Undefined:
    case YAML::NodeType::Null:
      out.kind = ConfigNode::Kind::Null;
      break;
    case YAML::NodeType::Scalar:
      out.kind = ConfigNode::Kind::Scalar;
      out.scalar = node.Scalar();
      out.quoted = node.Tag() == "!";
      break;
    case YAML::NodeType::Sequence:
      out.kind = ConfigNode::Kind::Sequence;
      for (const auto& item : node) out.items.push_back(convert(item, file, diag, depth + 1, nodes));
      break;
    case YAML::NodeType::Map:
      out.kind = ConfigNode::Kind::Map;
      for (const auto& kv : node) {
        const SourceLoc keyLoc = locOf(kv.first.Mark(), file);
        if (!kv.first.IsScalar()) {
          diag.error(keyLoc, "map keys must be plain names");
          continue;
        }
        const std::string key = kv.first.Scalar();
        if (const ConfigEntry* previous = out.find(key)) {
          diag.error(keyLoc,
                     "key '" + key + "' appears twice in the same map (first at " + previous->keyLoc.str() + ")");
          continue;
        }
        ConfigNode value = convert(kv.second, file, diag, depth + 1, nodes);
        if (value.loc.line == 0) value.loc = keyLoc;  // an empty value has no mark of its own
        out.entries.push_back({key, keyLoc, std::move(value)});
      }
      break;
  }
  return out;
}

void relocate(ConfigNode& node, const SourceLoc& loc) {
  node.loc = loc;
  for (auto& item : node.items) relocate(item, loc);
  for (auto& e : node.entries) {
    e.keyLoc = loc;
    relocate(e.node, loc);
  }
}

std::vector<std::string> splitPath(const std::string& path) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const auto dot = path.find('.', start);
    parts.push_back(path.substr(start, dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return parts;
}

std::string tagOf(const ConfigNode& stage) {
  if (!stage.isMap()) return {};
  const ConfigEntry* tag = stage.find("tag");
  return tag && tag->node.isScalar() ? tag->node.scalar : std::string();
}

void applyOverride(ConfigNode& root, const ConfigOverride& o, Diagnostics& diag) {
  const SourceLoc where{"--set " + o.path, 0, 0};
  const auto parts = splitPath(o.path);
  ConfigNode value;
  try {
    value = parseYaml(o.value, where.file);
  } catch (const ConfigError& e) {
    diag.error(where, "value '" + o.value + "' is not valid YAML");
    return;
  }
  relocate(value, where);
  if (!root.isMap()) return;  // reported by the structural checks
  if (parts.size() == 2 && parts[0] == "run") {
    ConfigEntry* run = root.find("run");
    if (!run) {
      ConfigNode empty;
      empty.kind = ConfigNode::Kind::Map;
      root.set("run", empty, where);
      run = root.find("run");
    }
    if (run->node.isNull()) run->node.kind = ConfigNode::Kind::Map;
    if (run->node.isMap()) run->node.set(parts[1], std::move(value), where);
    return;
  }
  const bool stagePath = parts.size() >= 3 && parts[0] == "stages" &&
                         ((parts.size() == 4 && parts[2] == "options") || (parts.size() == 3 && parts[2] == "inputs"));
  if (!stagePath) {
    diag.error(where,
               "cannot override '" + o.path + "' (allowed: stages.TAG.options.KEY, stages.TAG.inputs or run.KEY)");
    return;
  }
  ConfigEntry* stages = root.find("stages");
  std::vector<std::string> tags;
  if (stages && stages->node.isSequence()) {
    for (auto& stage : stages->node.items) {
      const std::string tag = tagOf(stage);
      tags.push_back(tag);
      if (tag != parts[1]) continue;
      if (parts[2] == "inputs") {
        stage.set("inputs", std::move(value), where);
        return;
      }
      ConfigEntry* options = stage.find("options");
      if (!options) {
        ConfigNode empty;
        empty.kind = ConfigNode::Kind::Map;
        stage.set("options", empty, where);
        options = stage.find("options");
      }
      if (options->node.isNull()) options->node.kind = ConfigNode::Kind::Map;
      if (!options->node.isMap()) return;  // reported by the option checks
      options->node.set(parts[3], std::move(value), where);
      return;
    }
  }
  diag.error(where, "no stage has tag '" + parts[1] + "' (allowed: " + joinList(tags) + ")");
}

// Reports unknown keys of a map; `allowed` lists the known ones.
void checkKeys(const ConfigNode& map, const std::vector<std::string>& allowed, const std::string& context,
               const std::string& prefix, Diagnostics& diag) {
  for (const auto& e : map.entries) {
    if (std::find(allowed.begin(), allowed.end(), e.key) != allowed.end()) continue;
    const std::string near = closestMatch(e.key, allowed);
    diag.error(e.keyLoc, context + prefix + e.key + ": unknown key '" + e.key + "' (allowed: " + joinList(allowed) +
                             ")" + (near.empty() ? "" : "; did you mean '" + near + "'?"));
  }
}

std::optional<std::int64_t> integerOf(const ConfigNode& n) {
  if (!n.isScalar() || n.quoted) return std::nullopt;
  std::int64_t v = 0;
  auto [ptr, ec] = std::from_chars(n.scalar.data(), n.scalar.data() + n.scalar.size(), v);
  if (ec != std::errc() || ptr != n.scalar.data() + n.scalar.size() || n.scalar.empty()) return std::nullopt;
  return v;
}

void parseRun(const ConfigNode& node, RunSettings& run, Diagnostics& diag) {
  if (!node.isMap()) {
    diag.error(node.loc, "run: " + node.describe() + " is " + node.kindName() +
                             ", not a map (allowed: a map with output, seed, threads)");
    return;
  }
  checkKeys(node, {"output", "seed", "threads"}, "", "run.", diag);
  if (const ConfigEntry* e = node.find("output")) {
    run.outputLoc = e->node.loc;
    if (!e->node.isScalar() || e->node.scalar.empty())
      diag.error(e->node.loc,
                 "run.output: " + e->node.describe() + " is not a folder name (allowed: a non-empty path)");
    else
      run.output = e->node.scalar;
  }
  if (const ConfigEntry* e = node.find("seed")) {
    run.seedLoc = e->node.loc;
    const auto v = integerOf(e->node);
    if (!v || *v < 0)
      diag.error(e->node.loc, "run.seed: " + e->node.describe() + " is not allowed (allowed: an integer >= 0)");
    else
      run.seed = std::uint64_t(*v);
  }
  if (const ConfigEntry* e = node.find("threads")) {
    run.threadsLoc = e->node.loc;
    const auto v = integerOf(e->node);
    if (!v || *v < 0 || *v > 4096)
      diag.error(e->node.loc, "run.threads: " + e->node.describe() +
                                  " is not allowed (allowed: an integer >= 0 and <= 4096; 0 = all cores)");
    else
      run.threads = int(*v);
  }
}

void parseStage(const ConfigNode& node, std::size_t index, StageEntry& s, Diagnostics& diag) {
  s.loc = node.loc;
  const std::string fallback = "stages[" + std::to_string(index) + "]";
  if (!node.isMap()) {
    diag.error(node.loc, fallback + ": " + node.describe() + " is " + node.kindName() +
                             ", not a map (allowed: a map with tag, type, inputs, options)");
    return;
  }
  const ConfigEntry* tag = node.find("tag");
  if (!tag) {
    diag.error(node.loc, fallback + ": tag: required key is missing (allowed: a name of letters, digits, '_' and '-')");
  } else {
    s.tagLoc = tag->node.loc;
    if (!tag->node.isScalar() || !isStageTag(tag->node.scalar))
      diag.error(tag->node.loc, fallback + ": tag: " + tag->node.describe() +
                                    " is not allowed (allowed: a name of letters, digits, '_' and '-', at most " +
                                    std::to_string(kMaxTagLength) + " characters, used as a folder name)");
    else
      s.tag = tag->node.scalar;
  }
  const std::string context = s.tag.empty() ? fallback : "stage '" + s.tag + "'";
  checkKeys(node, {"tag", "type", "inputs", "options"}, context, ": ", diag);
  const ConfigEntry* type = node.find("type");
  if (!type) {
    diag.error(node.loc,
               context + ": type: required key is missing (allowed: a stage type; see run_pipeline --list-stages)");
  } else {
    s.typeLoc = type->node.loc;
    if (!type->node.isScalar())
      diag.error(type->node.loc, context + ": type: " + type->node.describe() + " is not a stage type name");
    else
      s.type = type->node.scalar;
  }
  if (const ConfigEntry* inputs = node.find("inputs")) {
    s.inputsGiven = true;
    s.inputsLoc = inputs->node.loc;
    auto addInput = [&](const ConfigNode& n) {
      if (!n.isScalar() || n.scalar.empty()) {
        diag.error(n.loc,
                   context + ": inputs: " + n.describe() + " is not a stage tag (allowed: tags of other stages)");
        return;
      }
      s.inputs.push_back(n.scalar);
      s.inputLocs.push_back(n.loc);
    };
    if (inputs->node.isSequence())
      for (const auto& item : inputs->node.items) addInput(item);
    else if (!inputs->node.isNull())
      addInput(inputs->node);
  }
  if (const ConfigEntry* options = node.find("options")) {
    s.options = options->node;
    s.optionsLoc = options->keyLoc;
  } else {
    s.optionsLoc = node.loc;
  }
}

// Reports tags used twice, inputs that name no stage, and cycles.
void checkGraph(std::vector<StageEntry>& stages, Diagnostics& diag) {
  std::map<std::string, std::size_t> byTag;
  std::vector<std::string> tags;
  for (std::size_t i = 0; i < stages.size(); ++i) {
    if (stages[i].tag.empty()) continue;
    auto [it, inserted] = byTag.emplace(stages[i].tag, i);
    if (!inserted)
      diag.error(stages[i].tagLoc, "stage '" + stages[i].tag + "': tag: '" + stages[i].tag +
                                       "' is already used by the stage at " + stages[it->second].tagLoc.str() +
                                       " (allowed: a tag used once)");
    else
      tags.push_back(stages[i].tag);
  }
  for (std::size_t i = 0; i < stages.size(); ++i) {
    auto& s = stages[i];
    if (!s.inputsGiven && i > 0 && !stages[i - 1].tag.empty()) s.inputs = {stages[i - 1].tag};
    for (std::size_t k = 0; k < s.inputs.size() && s.inputsGiven; ++k) {
      if (byTag.count(s.inputs[k])) continue;
      std::vector<std::string> others;
      for (const auto& t : tags)
        if (t != s.tag) others.push_back(t);
      const std::string near = closestMatch(s.inputs[k], others);
      diag.error(s.inputLocs[k], "stage '" + s.tag + "': inputs: '" + s.inputs[k] +
                                     "' is not a stage tag (allowed: " + (others.empty() ? "none" : joinList(others)) +
                                     ")" + (near.empty() ? "" : "; did you mean '" + near + "'?"));
    }
  }
  // Depth-first search; a grey node reached again closes a cycle.
  std::vector<int> colour(stages.size(), 0);
  std::vector<std::size_t> path;
  bool reported = false;
  std::function<void(std::size_t)> visit = [&](std::size_t i) {
    colour[i] = 1;
    path.push_back(i);
    for (const auto& input : stages[i].inputs) {
      auto it = byTag.find(input);
      if (it == byTag.end() || reported) continue;
      const std::size_t j = it->second;
      if (colour[j] == 1) {
        std::vector<std::string> cycle;
        auto start = std::find(path.begin(), path.end(), j);
        for (auto p = start; p != path.end(); ++p) cycle.push_back(stages[*p].tag);
        cycle.push_back(stages[j].tag);
        diag.error(stages[j].inputsLoc.line ? stages[j].inputsLoc : stages[j].loc,
                   "stage '" + stages[j].tag + "': inputs: the stages form a cycle: " + joinList(cycle, " <- ") +
                       " (allowed: inputs that lead back to no stage itself)");
        reported = true;
      } else if (colour[j] == 0) {
        visit(j);
      }
    }
    path.pop_back();
    colour[i] = 2;
  };
  for (std::size_t i = 0; i < stages.size(); ++i)
    if (colour[i] == 0 && !stages[i].tag.empty()) visit(i);
}

}  // namespace

ConfigNode parseYaml(const std::string& text, const std::string& file) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError({{locOf(e.mark, file), "invalid YAML: " + e.msg}});
  }
  Diagnostics diag;
  std::size_t nodes = 0;
  ConfigNode out = convert(root, file, diag, 0, nodes);
  if (out.loc.line == 0) out.loc = {file, 1, 1};
  diag.throwIfAny();
  return out;
}

ConfigOverride parseOverride(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw Error("--set " + text + ": expected PATH=VALUE, for example stages.read.options.voxel_size=0.02");
  return {text.substr(0, eq), text.substr(eq + 1)};
}

PipelineConfig parseConfig(const std::string& text, const std::string& file,
                           const std::vector<ConfigOverride>& overrides) {
  ConfigNode root = parseYaml(text, file);
  Diagnostics diag;
  for (const auto& o : overrides) applyOverride(root, o, diag);
  PipelineConfig config;
  config.file = file;
  if (!root.isMap()) {
    diag.error(root.loc, "the config is " + root.kindName() + ", not a map (allowed: a map with version, run, stages)");
    diag.throwIfAny();
  }
  checkKeys(root, {"version", "run", "stages"}, "", "", diag);
  const ConfigEntry* version = root.find("version");
  if (!version) {
    diag.error(root.loc, "version: required key is missing (allowed: 1)");
  } else if (const auto v = integerOf(version->node); !v || *v != 1) {
    diag.error(version->node.loc, "version: " + version->node.describe() + " is not supported (allowed: 1)");
  }
  if (const ConfigEntry* run = root.find("run")) parseRun(run->node, config.run, diag);
  const ConfigEntry* stages = root.find("stages");
  if (!stages) {
    diag.error(root.loc, "stages: required key is missing (allowed: a list of stages)");
  } else if (!stages->node.isSequence() || stages->node.items.empty()) {
    diag.error(stages->node.loc,
               "stages: " + stages->node.describe() + " is not allowed (allowed: a non-empty list of stages)");
  } else {
    config.stages.resize(stages->node.items.size());
    for (std::size_t i = 0; i < config.stages.size(); ++i) parseStage(stages->node.items[i], i, config.stages[i], diag);
    checkGraph(config.stages, diag);
  }
  config.problems = diag.list();
  return config;
}

namespace {
std::string readYamlText(const std::filesystem::path& file, const std::string& what) {
  try {
    // A config of more than 16 MB is not one (a path to /dev/zero, a scan given by mistake).
    return readFile(file, 16000000);
  } catch (const Error& e) {
    const std::string reason = e.what();
    const auto colon = reason.rfind(": ");
    throw ConfigError(
        {{{file.string(), 0, 0},
          "cannot read the " + what + " file" + (colon == std::string::npos ? "" : reason.substr(colon))}});
  }
}
}  // namespace

ConfigNode loadYamlMap(const std::filesystem::path& file, const std::string& what) {
  ConfigNode root = parseYaml(readYamlText(file, what), file.string());
  if (!root.isMap()) throw ConfigError({{root.loc, "the " + what + " file is " + root.kindName() + ", not a map"}});
  return root;
}

PipelineConfig loadConfig(const std::filesystem::path& path, const std::vector<ConfigOverride>& overrides) {
  return parseConfig(readYamlText(path, "config"), path.string(), overrides);
}

}  // namespace aff
