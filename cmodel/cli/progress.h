// Progress of a long command on stderr: on a terminal a one-line bar with the stage and the time
// left; otherwise (a log, a pipe) a plain line at each change of stage and at most every
// kPlainIntervalSeconds, so that a log shows where a run is (or was, when it was killed). Nothing with
// --quiet.
#pragma once

#include <chrono>
#include <string>

namespace famc::cli {

class Progress {
 public:
  static constexpr double kPlainIntervalSeconds = 5.0;

  // `task` names the run in the plain lines, e.g. "famc encode".
  Progress(std::string task, bool quiet);
  ~Progress() { finish(); }
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  // fraction in 0..1 of the whole run; `stage` says what it is doing. Cheap when nothing is drawn.
  void update(double fraction, const std::string& stage);
  // Erases the bar, so that the report that follows starts on a clean line.
  void finish();

 private:
  using Clock = std::chrono::steady_clock;
  enum class Mode { off, bar, lines };

  std::string eta_text(double fraction, double elapsed) const;

  std::string task_;
  Mode mode_;
  Clock::time_point start_ = Clock::now();
  double last_line_ = -1e9;  // seconds since start of the last plain line
  bool drawn_ = false;
  int percent_ = -1;
  std::string stage_;
};

}  // namespace famc::cli
