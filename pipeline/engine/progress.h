// Progress of long loops: a redrawn bar with rate and ETA on a terminal, plain periodic log lines
// (every 10 s) when stderr is a batch log. Thread-safe: TBB bodies call advance() concurrently.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <mutex>
#include <string>

namespace aff {

class Progress {
 public:
  /// `label` names the loop ("[read] scenes"); `total` is the number of steps (0 if unknown).
  Progress(std::string label, std::uint64_t total);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  void advance(std::uint64_t steps = 1);
  /// Prints the final line; called by the destructor if not before.
  void finish();

  /// "12/40 (30%), 2.5/s, ETA 11 s" for the given state (exposed for tests).
  static std::string describe(std::uint64_t done, std::uint64_t total, double seconds);

 private:
  void print(bool final);

  std::string label_;
  std::uint64_t total_;
  std::atomic<std::uint64_t> done_{0};
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_;
  std::mutex mutex_;
  bool terminal_;
  bool finished_ = false;
  std::uint64_t printed_ = ~std::uint64_t(0);  // the count shown by the last line
};

}  // namespace aff
