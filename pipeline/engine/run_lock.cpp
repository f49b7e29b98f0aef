#include "pipeline/engine/run_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <ctime>

namespace aff {

std::optional<RunLock> RunLock::acquire(const std::filesystem::path& path, std::string& whyNot) {
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) {
    whyNot = path.string() + ": cannot open the run's lock file: " + std::strerror(errno);
    return std::nullopt;
  }
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const int error = errno;
    char holder[512] = {};
    const ssize_t n = ::pread(fd, holder, sizeof holder - 1, 0);
    ::close(fd);
    std::string who = n > 0 ? std::string(holder, std::size_t(n)) : std::string("unknown");
    while (!who.empty() && (who.back() == '\n' || who.back() == ' ')) who.pop_back();
    whyNot = error == EWOULDBLOCK ? path.parent_path().string() + " is in use by another run (" + who + "; lock file " +
                                        path.string() + "); wait for it to finish, or give this run another run.output"
                                  : path.string() + ": cannot lock: " + std::strerror(error);
    return std::nullopt;
  }
  char host[256] = {};
  ::gethostname(host, sizeof host - 1);
  const std::time_t now = std::time(nullptr);
  char when[32] = {};
  std::strftime(when, sizeof when, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  const std::string text =
      "host " + std::string(host) + ", pid " + std::to_string(::getpid()) + ", started " + when + "\n";
  if (::ftruncate(fd, 0) != 0 || ::pwrite(fd, text.data(), text.size(), 0) != ssize_t(text.size())) {
    // The lock holds without its description; a second run's message will say "unknown".
  }
  return RunLock(fd);
}

RunLock::~RunLock() {
  if (fd_ < 0) return;
  // Nobody holds it now: a later run that finds it held (by a process that does not write here, such
  // as flock(1)) must not quote this one.
  if (::ftruncate(fd_, 0) != 0) {
  }
  ::close(fd_);  // releases the lock
}

}  // namespace aff
