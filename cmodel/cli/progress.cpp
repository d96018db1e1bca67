#include "progress.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace famc::cli {

constexpr int kBarWidth = 30;

Progress::Progress(std::string task, bool quiet)
    : task_(std::move(task)), mode_(quiet ? Mode::off : isatty(fileno(stderr)) ? Mode::bar : Mode::lines) {}

std::string Progress::eta_text(double fraction, double elapsed) const {
  // An estimate from the first percent or the first second is mostly noise.
  if (fraction < 0.01 || elapsed < 1.0 || fraction >= 1.0) return {};
  const double left = elapsed * (1.0 - fraction) / fraction;
  char buf[48];
  if (left < 60) std::snprintf(buf, sizeof buf, ", about %.0f s left", left);
  else std::snprintf(buf, sizeof buf, ", about %.0f min left", left / 60);
  return buf;
}

void Progress::update(double fraction, const std::string& stage) {
  if (mode_ == Mode::off) return;
  fraction = std::clamp(fraction, 0.0, 1.0);
  const int percent = static_cast<int>(fraction * 100.0);
  const bool new_stage = stage != stage_;
  if (percent == percent_ && !new_stage) return;
  percent_ = percent;
  stage_ = stage;
  const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
  if (mode_ == Mode::bar) {
    const int filled = percent * kBarWidth / 100;
    const std::string bar = std::string(filled, '#') + std::string(kBarWidth - filled, '.');
    // \r returns to the start of the line; \033[K clears what a longer line left behind.
    std::fprintf(stderr, "\r[%s] %3d%% %s, %.0f s%s\033[K", bar.c_str(), percent, stage.c_str(), elapsed,
                 eta_text(fraction, elapsed).c_str());
    std::fflush(stderr);
    drawn_ = true;
    return;
  }
  if (!new_stage && elapsed - last_line_ < kPlainIntervalSeconds) return;
  last_line_ = elapsed;
  std::fprintf(stderr, "%s: %3d %% %s, %.1f s%s\n", task_.c_str(), percent, stage.c_str(), elapsed,
               eta_text(fraction, elapsed).c_str());
  std::fflush(stderr);
}

void Progress::finish() {
  if (!drawn_) return;
  std::fprintf(stderr, "\r\033[K");
  std::fflush(stderr);
  drawn_ = false;
}

}  // namespace famc::cli
