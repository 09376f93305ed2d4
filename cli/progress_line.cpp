#include "progress_line.h"

#include <csignal>
#include <cstdio>
#include <utility>

#include <unistd.h>

namespace primseg::cli {

namespace {

volatile std::sig_atomic_t interruptRequested = 0;

extern "C" void onInterrupt(int /*signal*/) {
  interruptRequested = 1;
}

}  // namespace

ProgressLine::ProgressLine(std::string label)
    : label_(std::move(label)), enabled_(isatty(STDERR_FILENO) == 1) {
  interruptRequested = 0;
  previousHandler_ = std::signal(SIGINT, onInterrupt);
  if (previousHandler_ == SIG_ERR) previousHandler_ = SIG_DFL;
}

ProgressLine::~ProgressLine() {
  finish();
  std::signal(SIGINT, previousHandler_);
}

ProgressCallback ProgressLine::callback() {
  return [this](double fraction) { return update(fraction); };
}

bool ProgressLine::update(double fraction) {
  if (enabled_) {
    if (!(fraction >= 0.0)) fraction = 0.0;
    if (fraction > 1.0) fraction = 1.0;
    const int percent = static_cast<int>(fraction * 100.0);
    if (percent != lastPercent_) {
      lastPercent_ = percent;
      std::fprintf(stderr, "\r%s %3d%%", label_.c_str(), percent);
      std::fflush(stderr);
      drawn_ = true;
    }
  }
  return interruptRequested == 0;
}

void ProgressLine::finish() {
  if (drawn_) {
    std::fprintf(stderr, "\r\033[K");
    std::fflush(stderr);
    drawn_ = false;
  }
}

}  // namespace primseg::cli
