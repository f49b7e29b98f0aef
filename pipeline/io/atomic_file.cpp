#include "pipeline/io/atomic_file.h"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

#include "pipeline/core/error.h"
#include "pipeline/core/regular_file.h"

namespace aff {
namespace fs = std::filesystem;

namespace {
constexpr std::string_view kTempMarker = ".partial-";

// Set once by the runner before any worker thread starts, read by every writer after.
std::string& temporaryToken() {
  static std::string token = "p";
  return token;
}

fs::path makeTempPath(const fs::path& finalPath) {
  return finalPath.parent_path() / temporaryName(finalPath.filename().string());
}
}  // namespace

void setTemporaryToken(const std::string& token) {
  const bool plain = !token.empty() && std::all_of(token.begin(), token.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) != 0;
  });
  if (!plain) throw Error("internal error: temporary token '" + token + "' is not letters and digits");
  temporaryToken() = token;
}

std::string temporaryName(const std::string& base) {
  static std::atomic<unsigned> counter{0};
  std::ostringstream name;
  name << "." << base << kTempMarker << temporaryToken() << "-" << ::getpid() << "-" << counter++;
  return name.str();
}

AtomicFile::AtomicFile(fs::path finalPath) : final_(std::move(finalPath)), temp_(makeTempPath(final_)) {
  if (!final_.parent_path().empty()) {
    std::error_code ec;
    fs::create_directories(final_.parent_path(), ec);
    if (ec) throw Error(final_.parent_path().string() + ": cannot create folder: " + ec.message());
  }
  out_.open(temp_, std::ios::binary | std::ios::trunc);
  if (!out_) throw Error(final_.string() + ": cannot open for writing: " + std::strerror(errno));
}

AtomicFile::~AtomicFile() {
  if (committed_) return;
  out_.close();
  std::error_code ec;
  fs::remove(temp_, ec);
}

void AtomicFile::commit() {
  out_.flush();
  if (!out_) throw Error(final_.string() + ": write failed (disk full?)");
  out_.close();
  if (out_.fail()) throw Error(final_.string() + ": closing the file failed");
  // On the disk before it takes the final name: a crash after the rename never leaves a name whose
  // bytes were still only in the page cache.
  const int fd = ::open(temp_.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0 || ::fsync(fd) != 0) {
    const int error = errno;
    if (fd >= 0) ::close(fd);
    throw Error(final_.string() + ": writing it to disk failed: " + std::strerror(error));
  }
  ::close(fd);
  std::error_code ec;
  fs::rename(temp_, final_, ec);
  if (ec) throw Error(final_.string() + ": cannot rename temporary into place: " + ec.message());
  committed_ = true;
}

void writeFileAtomic(const fs::path& path, const std::function<void(std::ostream&)>& writer) {
  AtomicFile file(path);
  writer(file.stream());
  file.commit();
}

void writeFileAtomic(const fs::path& path, std::string_view contents) {
  writeFileAtomic(
      path, [&](std::ostream& out) { out.write(contents.data(), static_cast<std::streamsize>(contents.size())); });
}

bool isAtomicTempName(const std::string& filename) {
  return !filename.empty() && filename[0] == '.' && filename.find(kTempMarker) != std::string::npos;
}

std::optional<TemporaryOwner> temporaryOwnerOf(const std::string& filename) {
  if (!isAtomicTempName(filename)) return std::nullopt;
  const std::string tail = filename.substr(filename.rfind(kTempMarker) + kTempMarker.size());
  TemporaryOwner owner;
  std::size_t at = 0;
  // "<token>-<pid>-<n>", or "<pid>-<n>" from before tokens.
  if (!tail.empty() && !std::isdigit(static_cast<unsigned char>(tail[0]))) {
    const auto dash = tail.find('-');
    if (dash == std::string::npos) return owner;
    owner.token = tail.substr(0, dash);
    at = dash + 1;
  }
  owner.pid = std::strtol(tail.c_str() + at, nullptr, 10);
  return owner;
}

bool writerProcessRuns(const TemporaryOwner& owner) {
  return owner.pid == ::getpid() || (owner.pid > 0 && ::kill(pid_t(owner.pid), 0) == 0);
}

int removeStaleTemporaries(const fs::path& folder) { return removeStaleTemporaries(folder, writerProcessRuns); }

int removeStaleTemporaries(const fs::path& folder, const std::function<bool(const TemporaryOwner&)>& writerAlive,
                           bool below) {
  int removed = 0;
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) return 0;
  // Collected first, removed after: removing while iterating would invalidate the iterator.
  std::vector<fs::path> stale;
  for (auto it = fs::recursive_directory_iterator(folder, fs::directory_options::skip_permission_denied, ec);
       !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
    if (!below) it.disable_recursion_pending();
    const std::string name = it->path().filename().string();
    std::error_code entry;  // one unreadable entry must not end the walk
    if (it->is_symlink(entry) || !isAtomicTempName(name)) continue;
    const bool folder = it->is_directory(entry);
    if (folder) it.disable_recursion_pending();  // kept, or removed whole: nothing inside to look at
    // Another process (a parallel shard) may be writing it right now: keep those of live writers.
    if (writerAlive(*temporaryOwnerOf(name))) continue;
    stale.push_back(it->path());
  }
  for (const auto& path : stale)
    if (fs::remove_all(path, ec) > 0) ++removed;
  return removed;
}

std::vector<fs::path> listFiles(const fs::path& folder, const std::string& extension, const std::string& what) {
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) throw Error(folder.string() + ": " + what + " folder does not exist");
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(folder, ec))
    if (e.is_regular_file() && e.path().extension() == extension) files.push_back(e.path());
  if (ec) throw Error(folder.string() + ": cannot list folder: " + ec.message());
  std::sort(files.begin(), files.end());
  return files;
}

std::string readFile(const fs::path& path, std::uintmax_t maxBytes) {
  const std::uintmax_t size = regularFileSize(path);
  if (size > maxBytes) {
    char message[160];
    std::snprintf(message, sizeof message, ": is %.1f MB, more than the %.1f MB such a file may be", double(size) / 1e6,
                  double(maxBytes) / 1e6);
    throw Error(path.string() + message);
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path.string() + ": cannot open file: " + std::strerror(errno));
  std::ostringstream s;
  s << in.rdbuf();
  if (in.bad()) throw Error(path.string() + ": read error");
  return s.str();
}

}  // namespace aff
