// A one-line progress bar on stderr for long runs (the encoder's EncoderConfig::progress). It draws
// only when stderr is a terminal, so that logs, pipes and tests see nothing of it.
#pragma once

#include <string>

namespace famc::cli {

class ProgressBar {
 public:
  ProgressBar();
  ~ProgressBar() { finish(); }
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  // fraction in 0..1; redraws only when the whole percent or the stage changes.
  void update(double fraction, const char* stage);
  // Erases the bar, so that the summary that follows starts on a clean line.
  void finish();

 private:
  bool enabled_;
  bool drawn_ = false;
  int percent_ = -1;
  std::string stage_;
};

}  // namespace famc::cli
