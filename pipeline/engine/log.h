// Logging for the engine and the stages (spdlog behind this interface): messages go to stderr,
// coloured on a terminal and plain in batch logs.
#pragma once

#include <memory>
#include <string>

namespace aff::log {

enum class Level { Debug, Info, Warn, Error, Off };

void debug(const std::string& message);
void info(const std::string& message);
void warn(const std::string& message);
void error(const std::string& message);

void setLevel(Level level);
/// Parses "debug", "info", "warn", "error" or "off"; throws aff::Error naming the allowed values.
Level parseLevel(const std::string& text);

/// True when stderr is a terminal (progress bars) rather than a file or pipe (plain log lines).
bool stderrIsTerminal();

/// Progress bars say whether their line is on the terminal, so that a log message first clears it
/// instead of being glued to the bar's end.
void setProgressLineShown(bool shown);

/// Also appends every message to `path` (the run's log file) until closeFile(). Throws aff::Error
/// naming the file if it cannot be opened.
void openFile(const std::string& path);
void closeFile();

/// Captures log messages while alive (for tests).
class Capture {
 public:
  Capture();
  ~Capture();
  Capture(const Capture&) = delete;
  Capture& operator=(const Capture&) = delete;
  std::string text() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace aff::log
