// Atomic file output: everything the pipeline writes goes to a temporary name in the destination
// folder and is renamed into place only once complete, so a killed or failing run never leaves a
// half-written file under a final name.
#pragma once

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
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

/// Who wrote a temporary: ".<name>.partial-<token>-<pid>-<n>". The token names the run (the runner
/// sets it to its lock's name, so that a run on another host, whose pid says nothing here, is judged
/// by its lock); names from before tokens existed have an empty token and the pid alone.
struct TemporaryOwner {
  std::string token;
  long pid = 0;
};

/// Sets the token this process's temporaries carry (letters and digits; "p" until set). Call it
/// before any thread writes files.
void setTemporaryToken(const std::string& token);
/// ".<base>.partial-<token>-<pid>-<n>": a fresh temporary name, for files and scratch folders.
std::string temporaryName(const std::string& base);
/// True for the temporary names AtomicFile uses (left behind only by a killed process).
bool isAtomicTempName(const std::string& filename);
/// The writer named in a temporary's name; nullopt for other names.
std::optional<TemporaryOwner> temporaryOwnerOf(const std::string& filename);
/// Removes temporaries in `folder` and, when `below`, every folder below it (files, and scratch
/// folders named like them, whole) whose writer `writerAlive` says is gone (a live one, such as a
/// parallel shard, may still commit its own); returns how many were removed.
int removeStaleTemporaries(const std::filesystem::path& folder,
                           const std::function<bool(const TemporaryOwner&)>& writerAlive, bool below = true);
/// Whether the pid of `owner` is this process or another that runs on this host: all a name without
/// a run token tells.
bool writerProcessRuns(const TemporaryOwner& owner);
/// The same, judging writers by writerProcessRuns (this process's own are kept).
int removeStaleTemporaries(const std::filesystem::path& folder);

/// The regular files in `folder` whose names end in `extension` (".yaml"), sorted. Throws aff::Error
/// "<folder>: <what> folder does not exist" when it is missing.
std::vector<std::filesystem::path> listFiles(const std::filesystem::path& folder, const std::string& extension,
                                             const std::string& what);

/// Reads a whole regular file (symlinks followed) of at most `maxBytes`. Throws aff::Error naming
/// the file if it is not a regular file (a folder, a FIFO, a device: see regularFileSize), is
/// larger, or cannot be read.
std::string readFile(const std::filesystem::path& path, std::uintmax_t maxBytes = UINTMAX_MAX);

}  // namespace aff
