// One run at a time per output folder (and shard): an advisory lock (flock) on a file in the folder,
// held for the whole run and released by the kernel when the process ends however it ends, so a
// killed run never leaves a stale lock. The file says who holds it (host, pid, start time), for the
// message a second run gets. On NFS, flock is carried out as a POSIX lock, which a process loses
// when it closes any descriptor of the file: so a process never probes a lock it holds itself.
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>

namespace aff {

class RunLock {
 public:
  /// Takes the lock `path`, or returns the reason it cannot: "<folder> is in use by another run
  /// (host h, pid p, started t) ...". Never blocks.
  static std::optional<RunLock> acquire(const std::filesystem::path& path, std::string& whyNot);
  /// Takes the lock `path`, waiting as long as another process holds it; `onWait` is told who holds
  /// it (once) before the wait. Returns nullopt with `whyNot` only when the file cannot be used.
  static std::optional<RunLock> await(const std::filesystem::path& path, std::string& whyNot,
                                      const std::function<void(const std::string& holder)>& onWait);
  /// Who holds `path` now ("host h, pid p, started t"), or nullopt when no process does (or the file
  /// does not exist). Must not be called on a lock this process holds.
  static std::optional<std::string> holder(const std::filesystem::path& path);

  /// The holder the file still described when this lock was taken: a holder that ended without
  /// releasing it (killed), whose lock this one took over. Empty after a clean release.
  const std::string& previousHolder() const { return previous_; }

  RunLock(RunLock&& other) noexcept : fd_(other.fd_), previous_(std::move(other.previous_)) { other.fd_ = -1; }
  RunLock& operator=(RunLock&&) = delete;
  RunLock(const RunLock&) = delete;
  ~RunLock();

 private:
  RunLock(int fd, std::string previous) : fd_(fd), previous_(std::move(previous)) {}
  static std::optional<RunLock> take(const std::filesystem::path& path, bool wait, std::string& whyNot,
                                     const std::function<void(const std::string&)>& onWait);
  int fd_ = -1;
  std::string previous_;
};

}  // namespace aff
