// vbeltcore — progress reports from inside long computations (the belt-chain
// dynamics, the thermal transient). The library never prints: a caller that
// wants to show progress passes a callback; reports are throttled in wall
// time so that a callback costs nothing measurable.
#pragma once

#include <chrono>
#include <functional>
#include <string>

namespace vbelt {

/// One report from inside a long computation.
struct ProgressInfo {
  std::string stage;     ///< "dynamics" or "thermal"
  double current = 0.0;  ///< amount done, in `unit` (simulated time [s], Newton iterations [-])
  double target = 0.0;   ///< amount expected at most, in `unit` (0 if unknown)
  std::string unit;      ///< "s" (simulated time) or "iterations"
  std::string text;      ///< short line, e.g. "t = 0.412 s simulated, 2 revolutions (change 0.031)"
  /// current / target clamped to [0, 1]; -1 if the target is unknown.
  double fraction() const {
    if (!(target > 0.0)) return -1.0;
    const double f = current / target;
    return f < 0.0 ? 0.0 : f > 1.0 ? 1.0 : f;
  }
};

using ProgressCallback = std::function<void(const ProgressInfo&)>;

/// Lets a report through at most once per `interval` of wall time [s]; the
/// first one `interval` after construction (short runs stay silent).
class ProgressThrottle {
 public:
  ProgressThrottle(const ProgressCallback& callback, double interval)
      : callback_(callback), interval_(interval), last_(std::chrono::steady_clock::now()) {}
  /// True if a callback is set and `interval` has passed since the last report.
  bool due() {
    if (!callback_) return false;
    const auto now = std::chrono::steady_clock::now();
    if (std::chrono::duration<double>(now - last_).count() < interval_) return false;
    last_ = now;
    return true;
  }
  void report(const ProgressInfo& info) const { callback_(info); }

 private:
  const ProgressCallback& callback_;
  double interval_;
  std::chrono::steady_clock::time_point last_;
};

}  // namespace vbelt
