// One run at a time per output folder (and shard): an advisory lock (flock) on a file in the folder,
// held for the whole run and released by the kernel when the process ends however it ends, so a
// killed run never leaves a stale lock. The file says who holds it (host, pid, start time), for the
// message a second run gets.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace aff {

class RunLock {
 public:
  /// Takes the lock `path`, or returns the reason it cannot: "<folder> is in use by another run
  /// (host h, pid p, started t) ...". Never blocks.
  static std::optional<RunLock> acquire(const std::filesystem::path& path, std::string& whyNot);
  RunLock(RunLock&& other) noexcept : fd_(other.fd_) { other.fd_ = -1; }
  RunLock& operator=(RunLock&&) = delete;
  RunLock(const RunLock&) = delete;
  ~RunLock();

 private:
  explicit RunLock(int fd) : fd_(fd) {}
  int fd_ = -1;
};

}  // namespace aff
