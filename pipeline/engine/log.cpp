#include "pipeline/engine/log.h"

#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/sinks/ostream_sink.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <mutex>
#include <sstream>

#include "pipeline/core/error.h"

namespace aff::log {
namespace {

std::shared_ptr<spdlog::logger> logger() {
  static std::shared_ptr<spdlog::logger> instance = [] {
    auto sink = std::make_shared<spdlog::sinks::stderr_color_sink_mt>();
    auto l = std::make_shared<spdlog::logger>("aff", sink);
    l->set_pattern("%H:%M:%S %^%l%$ %v");
    l->set_level(spdlog::level::info);
    l->flush_on(spdlog::level::info);
    return l;
  }();
  return instance;
}

std::shared_ptr<spdlog::sinks::sink> fileSink;
std::mutex fileMutex;
std::atomic<bool> progressLine{false};

void clearProgressLine() {
  if (progressLine.exchange(false)) {
    std::fputs("\r\033[K", stderr);
    std::fflush(stderr);
  }
}

}  // namespace

void debug(const std::string& m) {
  if (logger()->should_log(spdlog::level::debug)) clearProgressLine();
  logger()->debug(m);
}
void info(const std::string& m) {
  clearProgressLine();
  logger()->info(m);
}
void warn(const std::string& m) {
  clearProgressLine();
  logger()->warn(m);
}
void error(const std::string& m) {
  clearProgressLine();
  logger()->error(m);
}

void setProgressLineShown(bool shown) { progressLine = shown; }

void setLevel(Level level) {
  static const spdlog::level::level_enum map[] = {spdlog::level::debug, spdlog::level::info, spdlog::level::warn,
                                                  spdlog::level::err, spdlog::level::off};
  logger()->set_level(map[int(level)]);
}

Level parseLevel(const std::string& t) {
  if (t == "debug") return Level::Debug;
  if (t == "info") return Level::Info;
  if (t == "warn") return Level::Warn;
  if (t == "error") return Level::Error;
  if (t == "off") return Level::Off;
  throw Error("--log-level: '" + t + "' is not allowed (allowed: debug, info, warn, error, off)");
}

bool stderrIsTerminal() { return ::isatty(STDERR_FILENO) == 1; }

void openFile(const std::string& path) {
  std::lock_guard<std::mutex> lock(fileMutex);
  if (fileSink) return;
  try {
    fileSink = std::make_shared<spdlog::sinks::basic_file_sink_mt>(path, false);
  } catch (const spdlog::spdlog_ex& e) {
    throw Error(path + ": cannot open the log file: " + e.what());
  }
  fileSink->set_pattern("%Y-%m-%d %H:%M:%S.%e %l %v");
  logger()->sinks().push_back(fileSink);
}

void closeFile() {
  std::lock_guard<std::mutex> lock(fileMutex);
  if (!fileSink) return;
  auto& sinks = logger()->sinks();
  sinks.erase(std::remove(sinks.begin(), sinks.end(), fileSink), sinks.end());
  fileSink.reset();
}

struct Capture::Impl {
  std::ostringstream stream;
  std::shared_ptr<spdlog::sinks::ostream_sink_mt> sink;
};

Capture::Capture() : impl_(std::make_unique<Impl>()) {
  impl_->sink = std::make_shared<spdlog::sinks::ostream_sink_mt>(impl_->stream);
  impl_->sink->set_pattern("%l %v");
  logger()->sinks().push_back(impl_->sink);
}

Capture::~Capture() {
  auto& sinks = logger()->sinks();
  sinks.erase(std::remove(sinks.begin(), sinks.end(), impl_->sink), sinks.end());
}

std::string Capture::text() const {
  impl_->sink->flush();
  return impl_->stream.str();
}

}  // namespace aff::log
