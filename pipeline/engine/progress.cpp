#include "pipeline/engine/progress.h"

#include <algorithm>
#include <cstdio>

#include "pipeline/engine/log.h"

namespace aff {
namespace {
std::string formatSeconds(double s) {
  char out[32];
  if (s < 90)
    std::snprintf(out, sizeof out, "%.0f s", s);
  else if (s < 5400)
    std::snprintf(out, sizeof out, "%.0f min", s / 60);
  else
    std::snprintf(out, sizeof out, "%.1f h", s / 3600);
  return out;
}
}  // namespace

Progress::Progress(std::string label, std::uint64_t total)
    : label_(std::move(label)),
      total_(total),
      start_(std::chrono::steady_clock::now()),
      last_(start_),
      terminal_(log::stderrIsTerminal()) {}

Progress::~Progress() { finish(); }

std::string Progress::describe(std::uint64_t done, std::uint64_t total, double seconds) {
  char out[160];
  const double rate = seconds > 0 ? double(done) / seconds : 0.0;
  if (total == 0) {
    std::snprintf(out, sizeof out, "%llu, %.3g/s", static_cast<unsigned long long>(done), rate);
    return out;
  }
  const double pct = 100.0 * double(done) / double(total);
  std::string eta = rate > 0 && done < total ? ", ETA " + formatSeconds(double(total - done) / rate) : "";
  std::snprintf(out, sizeof out, "%llu/%llu (%.0f%%), %.3g/s", static_cast<unsigned long long>(done),
                static_cast<unsigned long long>(total), pct, rate);
  return out + eta;
}

void Progress::advance(std::uint64_t steps) {
  done_.fetch_add(steps, std::memory_order_relaxed);
  const auto now = std::chrono::steady_clock::now();
  const auto interval = terminal_ ? std::chrono::milliseconds(100) : std::chrono::milliseconds(10000);
  std::unique_lock<std::mutex> lock(mutex_, std::try_to_lock);
  if (!lock.owns_lock() || now - last_ < interval || finished_) return;
  last_ = now;
  print(false);
}

void Progress::finish() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (finished_) return;
  finished_ = true;
  print(true);
}

void Progress::print(bool final) {
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const std::string text = label_ + ": " + describe(done_.load(), total_, seconds);
  if (terminal_) {
    std::string bar;
    if (total_ > 0) {
      const auto filled = std::size_t(24 * std::min<std::uint64_t>(done_.load(), total_) / total_);
      bar = "[" + std::string(filled, '#') + std::string(24 - filled, '.') + "] ";
    }
    std::fprintf(stderr, "\r\033[K%s%s%s", bar.c_str(), text.c_str(), final ? "\n" : "");
    std::fflush(stderr);
    log::setProgressLineShown(!final);
  } else if ((!final || seconds >= 10) && done_.load() != printed_) {
    log::info(text);
  }
  printed_ = done_.load();
}

}  // namespace aff
