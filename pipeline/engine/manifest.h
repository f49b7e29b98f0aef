// The run manifest (`<output>/manifest.json`): for every stage and every item (scene, pair) it
// produced, the content hash of its inputs and options and the files it wrote. A re-run skips an item
// whose key is unchanged and whose files are still there, and redoes everything else.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace aff {

/// One file an item wrote; `path` is relative to the run's output folder.
struct FileRecord {
  std::string role;  // what the file is to later stages: "points", "mesh", "summary"
  std::string path;
  std::string hash;  // content hash, part of downstream keys
  std::uint64_t bytes = 0;
};

enum class ItemStatus { Done, Reused, Failed };

/// One unit of a stage's work, such as a scene.
struct ItemRecord {
  std::string name;
  std::string key;  // hash of everything the item's outputs depend on
  ItemStatus status = ItemStatus::Done;
  std::string message;  // the error, for failed items
  std::vector<FileRecord> files;
  bool ok() const { return status != ItemStatus::Failed; }
  const FileRecord* file(const std::string& role) const;
};

/// What a stage produced, as later stages see it.
struct StageResult {
  std::string tag;
  std::string type;
  std::filesystem::path dir;  // absolute or relative to the working directory
  std::vector<ItemRecord> items;
  const ItemRecord* item(const std::string& name) const;
};

/// Whether an item's recorded files are still the bytes that were written.
struct Intactness {
  bool intact = true;
  bool contentChanged = false;  // the size is the recorded one but the content hash is not
  std::string what;  // "<path> is missing", "<path> is N bytes, recorded M", "<path> changed since it was written
                     // (content hash)"
};
/// Checks every file of `item` (paths relative to `runDir`): its size first, then its content hash.
Intactness checkIntact(const ItemRecord& item, const std::filesystem::path& runDir);

/// The manifest file, loaded at the start of a run and rewritten (atomically) after every item.
class Manifest {
 public:
  /// Loads `path` if it exists; a corrupt manifest is reported as a warning and ignored (all redone).
  explicit Manifest(std::filesystem::path path);

  /// The recorded result of stage `tag`, if any, with `dir` resolved against `outputRoot`.
  std::optional<StageResult> stage(const std::string& tag) const;
  /// The recorded item, if it finished successfully.
  std::optional<ItemRecord> item(const std::string& tag, const std::string& name) const;

  /// Replaces the record of `result.tag` and saves.
  void putStage(const StageResult& result);
  /// Sets one item of stage `tag` and saves.
  void putItem(const std::string& tag, const std::string& type, const ItemRecord& item);
  /// Sets many items of stage `tag` (another manifest's, such as a shard's) and saves once.
  void importItems(const std::string& tag, const std::string& type, const std::vector<ItemRecord>& items);
  /// Removes items of stage `tag` not in `keep` and saves.
  void retainItems(const std::string& tag, const std::vector<std::string>& keep);

  const std::filesystem::path& path() const { return path_; }
  /// Writes the file (atomically) as it stands; every change above saves by itself.
  void save() const;

 private:
  struct Entry {
    std::string type;
    std::map<std::string, ItemRecord> items;
  };
  std::filesystem::path path_;
  std::map<std::string, Entry> stages_;
  mutable std::mutex mutex_;
};

}  // namespace aff
