// Progress of a long command on stderr: on a terminal a one-line bar with the stage and the time
// left; otherwise (a log, a pipe) a plain line at each change of stage and at most every
// kPlainIntervalSeconds, so that a log shows where a run is (or was, when it was killed). Nothing with
// --quiet.
//
// The shown fraction never goes back (a search that encodes several times restarts at 0: the bar
// waits for it), the time left never grows by more than the time that passed since it was last
// shown (the fractions a command reports are not proportional to time), and a heartbeat thread
// redraws the bar every second and writes a plain line every kPlainIntervalSeconds while the command
// reports nothing, so that something is on stderr within kFirstLineSeconds of the start.
#pragma once

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>

namespace famc::cli {

class Progress {
 public:
  static constexpr double kPlainIntervalSeconds = 5.0;
  static constexpr double kFirstLineSeconds = 1.0;

  // `task` names the run in the plain lines, e.g. "famc encode".
  Progress(std::string task, bool quiet);
  ~Progress() { finish(); }
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  // fraction in 0..1 of the whole run; `stage` says what it is doing. Cheap when nothing is drawn.
  void update(double fraction, const std::string& stage);
  // Stops the heartbeat and erases the bar, so that the report that follows starts on a clean line.
  void finish();

 private:
  using Clock = std::chrono::steady_clock;
  enum class Mode { off, bar, lines };

  double elapsed() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }
  // Under mutex_: draws the bar or writes a line with the current state.
  void draw(double elapsed);
  std::string eta_text(double elapsed);
  void heartbeat();

  std::string task_;
  Mode mode_;
  Clock::time_point start_ = Clock::now();
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stopping_ = false;
  std::thread heartbeat_;
  double last_line_ = -1e9;  // seconds since start of the last plain line
  bool drawn_ = false;
  double fraction_ = 0;      // the largest reported so far
  int percent_ = -1;
  std::string stage_ = "starting";
  double eta_ = -1, eta_shown_at_ = 0;  // the time left last shown (-1: none yet) and when
};

}  // namespace famc::cli
