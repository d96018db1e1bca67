#include "progress.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <string>

namespace famc::cli {

constexpr int kBarWidth = 30;

ProgressBar::ProgressBar() : enabled_(isatty(fileno(stderr)) != 0) {}

void ProgressBar::update(double fraction, const char* stage) {
  if (!enabled_) return;
  const int percent = static_cast<int>(std::clamp(fraction, 0.0, 1.0) * 100.0);
  if (percent == percent_ && stage_ == stage) return;
  percent_ = percent;
  stage_ = stage;
  const int filled = percent * kBarWidth / 100;
  const std::string bar = std::string(filled, '#') + std::string(kBarWidth - filled, '.');
  // \r returns to the start of the line; \033[K clears what a longer stage name left behind.
  std::fprintf(stderr, "\r[%s] %3d%% %s\033[K", bar.c_str(), percent, stage);
  std::fflush(stderr);
  drawn_ = true;
}

void ProgressBar::finish() {
  if (!drawn_) return;
  std::fprintf(stderr, "\r\033[K");
  std::fflush(stderr);
  drawn_ = false;
}

}  // namespace famc::cli
