// A one-line progress indicator on stderr while the segmentation runs, drawn only when stderr
// is a terminal (so logs and pipes stay clean), plus Ctrl-C as a clean cancel.
#pragma once

#include <string>

#include "primseg/segment.h"

namespace primseg::cli {

class ProgressLine {
 public:
  explicit ProgressLine(std::string label);
  ~ProgressLine();  // clears the line and restores the previous SIGINT handler
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  /// For segmentMesh: draws the percentage when it changes; returns false after Ctrl-C so the
  /// core cancels cleanly.
  ProgressCallback callback();

  /// Erases the line (idempotent).
  void finish();

 private:
  bool update(double fraction);

  std::string label_;
  bool enabled_ = false;
  bool drawn_ = false;
  int lastPercent_ = -1;
  void (*previousHandler_)(int) = nullptr;
};

}  // namespace primseg::cli
