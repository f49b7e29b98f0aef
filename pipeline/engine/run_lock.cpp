#include "pipeline/engine/run_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ctime>

namespace aff {

namespace {

// The holder's description in an open lock file ("" when released cleanly).
std::string describedHolder(int fd) {
  char text[512] = {};
  const ssize_t n = ::pread(fd, text, sizeof text - 1, 0);
  std::string who = n > 0 ? std::string(text, std::size_t(n)) : std::string();
  while (!who.empty() && (who.back() == '\n' || who.back() == ' ')) who.pop_back();
  return who;
}

std::string busyMessage(const std::filesystem::path& path, const std::string& who) {
  return path.parent_path().string() + " is in use by another run (" + (who.empty() ? "unknown" : who) +
         "; lock file " + path.string() + "); wait for it to finish, or give this run another run.output";
}

}  // namespace

std::optional<RunLock> RunLock::acquire(const std::filesystem::path& path, std::string& whyNot) {
  return take(path, false, whyNot, {});
}

std::optional<RunLock> RunLock::await(const std::filesystem::path& path, std::string& whyNot,
                                      const std::function<void(const std::string&)>& onWait) {
  return take(path, true, whyNot, onWait);
}

std::optional<RunLock> RunLock::take(const std::filesystem::path& path, bool wait, std::string& whyNot,
                                     const std::function<void(const std::string&)>& onWait) {
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) {
    whyNot = path.string() + ": cannot open the run's lock file: " + std::strerror(errno);
    return std::nullopt;
  }
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const int error = errno;
    if (error != EWOULDBLOCK) {
      ::close(fd);
      whyNot = path.string() + ": cannot lock: " + std::strerror(error);
      return std::nullopt;
    }
    if (!wait) {
      whyNot = busyMessage(path, describedHolder(fd));
      ::close(fd);
      return std::nullopt;
    }
    if (onWait) onWait(describedHolder(fd));
    int rc;
    while ((rc = ::flock(fd, LOCK_EX)) != 0 && errno == EINTR) {
    }
    if (rc != 0) {
      whyNot = path.string() + ": cannot lock: " + std::strerror(errno);
      ::close(fd);
      return std::nullopt;
    }
  }
  // A description left in the file belongs to a holder that never released the lock: it was killed.
  std::string previous = describedHolder(fd);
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
  return RunLock(fd, std::move(previous));
}

std::optional<std::string> RunLock::holder(const std::filesystem::path& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return std::nullopt;
  std::optional<std::string> who;
  if (::flock(fd, LOCK_SH | LOCK_NB) != 0) {
    const std::string text = describedHolder(fd);
    who = text.empty() ? std::string("unknown") : text;
  }
  ::close(fd);  // releases the shared lock taken when nobody held it
  return who;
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
