// Atomic file output: everything the pipeline writes goes to a temporary name in the destination
// folder and is renamed into place only once complete, so a killed or failing run never leaves a
// half-written file under a final name.
#pragma once

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace aff {

/// A file being written. The final path appears only after commit(); destroying an uncommitted
/// AtomicFile (an exception, an early return) removes the temporary.
class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path finalPath);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ostream& stream() { return out_; }
  const std::filesystem::path& tempPath() const { return temp_; }
  /// Flushes, checks for write errors, fsyncs and renames to the final path. Throws aff::Error on
  /// failure (the temporary is removed, nothing has the final name).
  void commit();

 private:
  std::filesystem::path final_;
  std::filesystem::path temp_;
  std::ofstream out_;
  bool committed_ = false;
};

/// Writes a whole file atomically through `writer`.
void writeFileAtomic(const std::filesystem::path& path, const std::function<void(std::ostream&)>& writer);
/// Writes `contents` atomically.
void writeFileAtomic(const std::filesystem::path& path, std::string_view contents);

/// True for the temporary names AtomicFile uses (left behind only by a killed process).
bool isAtomicTempName(const std::string& filename);
/// Removes temporaries in `folder` and every folder below it (files, and scratch folders named like
/// them, whole) left by processes that no longer run (a live process, such as a parallel shard, may
/// still commit its own); returns how many were removed.
int removeStaleTemporaries(const std::filesystem::path& folder);

/// The regular files in `folder` whose names end in `extension` (".yaml"), sorted. Throws aff::Error
/// "<folder>: <what> folder does not exist" when it is missing.
std::vector<std::filesystem::path> listFiles(const std::filesystem::path& folder, const std::string& extension,
                                             const std::string& what);

/// Reads a whole file. Throws aff::Error naming the file if it cannot be read.
std::string readFile(const std::filesystem::path& path);

}  // namespace aff
