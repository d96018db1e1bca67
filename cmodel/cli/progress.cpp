#include "progress.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace famc::cli {

constexpr int kBarWidth = 30;

Progress::Progress(std::string task, bool quiet)
    : task_(std::move(task)), mode_(quiet ? Mode::off : isatty(fileno(stderr)) ? Mode::bar : Mode::lines) {
  if (mode_ != Mode::off) heartbeat_ = std::thread([this] { heartbeat(); });
}

std::string Progress::eta_text(double elapsed) {
  // An estimate from the first percent or the first second is mostly noise.
  if (fraction_ < 0.01 || elapsed < 1.0 || fraction_ >= 1.0) return {};
  double left = elapsed * (1.0 - fraction_) / fraction_;
  if (eta_ >= 0) left = std::min(left, eta_ + (elapsed - eta_shown_at_));
  eta_ = left;
  eta_shown_at_ = elapsed;
  char buf[48];
  if (left < 60) std::snprintf(buf, sizeof buf, ", about %.0f s left", left);
  else std::snprintf(buf, sizeof buf, ", about %.0f min left", left / 60);
  return buf;
}

void Progress::draw(double elapsed) {
  if (mode_ == Mode::bar) {
    const int filled = percent_ * kBarWidth / 100;
    const std::string bar = std::string(filled, '#') + std::string(kBarWidth - filled, '.');
    // \r returns to the start of the line; \033[K clears what a longer line left behind.
    std::fprintf(stderr, "\r[%s] %3d%% %s, %.0f s%s\033[K", bar.c_str(), percent_, stage_.c_str(), elapsed,
                 eta_text(elapsed).c_str());
    std::fflush(stderr);
    drawn_ = true;
    return;
  }
  last_line_ = elapsed;
  std::fprintf(stderr, "%s: %3d %% %s, %.1f s%s\n", task_.c_str(), percent_, stage_.c_str(), elapsed,
               eta_text(elapsed).c_str());
  std::fflush(stderr);
}

void Progress::update(double fraction, const std::string& stage) {
  if (mode_ == Mode::off) return;
  std::lock_guard<std::mutex> lock(mutex_);
  if (stopping_) return;
  fraction_ = std::max(fraction_, std::clamp(fraction, 0.0, 1.0));
  const int percent = static_cast<int>(fraction_ * 100.0);
  const bool new_stage = stage != stage_;
  if (percent == percent_ && !new_stage) return;
  percent_ = percent;
  stage_ = stage;
  const double t = elapsed();
  if (mode_ == Mode::lines && !new_stage && t - last_line_ < kPlainIntervalSeconds) return;
  draw(t);
}

void Progress::heartbeat() {
  std::unique_lock<std::mutex> lock(mutex_);
  double next = kFirstLineSeconds;
  while (!wake_.wait_for(lock, std::chrono::duration<double>(std::max(0.0, next - elapsed())), [this] { return stopping_; })) {
    const double t = elapsed();
    if (percent_ < 0) percent_ = 0;
    if (mode_ == Mode::bar || t - last_line_ >= kPlainIntervalSeconds) draw(t);
    next = t + (mode_ == Mode::bar ? 1.0 : std::max(1.0, last_line_ + kPlainIntervalSeconds - t));
  }
}

void Progress::finish() {
  if (mode_ == Mode::off) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  if (heartbeat_.joinable()) heartbeat_.join();
  if (!drawn_) return;
  std::fprintf(stderr, "\r\033[K");
  std::fflush(stderr);
  drawn_ = false;
}

}  // namespace famc::cli
