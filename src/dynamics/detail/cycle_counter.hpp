// vbeltcore — half-cycle counter of the hysteresis model (private; used by
// the time-domain and the steady solver).
#pragma once

#include <cstddef>
#include <vector>

namespace vbelt::dynamics::detail {

// Half-cycle counter (docs/model/losses.md): reversals of a signal larger than a
// threshold close a half-cycle of range Δ = |peak − previous reversal|.
struct CycleCounter {
  std::vector<double> last_reversal, extreme;
  std::vector<int> direction;
  double threshold = 0.0;
  void init(std::size_t n, double thr) {
    last_reversal.assign(n, 0.0);
    extreme.assign(n, 0.0);
    direction.assign(n, 0);
    threshold = thr;
    started = false;
  }
  bool started = false;
  /// Feed one sample per point; returns Σ Δ² of the half-cycles closed.
  template <class F>
  double update(std::size_t n, F&& value) {
    double sum = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const double v = value(i);
      if (!started) {
        last_reversal[i] = extreme[i] = v;
        continue;
      }
      int& dir = direction[i];
      double& r = last_reversal[i];
      double& e = extreme[i];
      if (dir == 0) {
        if (v - r > threshold) {
          dir = 1;
          e = v;
        } else if (r - v > threshold) {
          dir = -1;
          e = v;
        }
      } else if (dir == 1) {
        if (v > e) {
          e = v;
        } else if (e - v > threshold) {
          sum += (e - r) * (e - r);
          r = e;
          e = v;
          dir = -1;
        }
      } else {
        if (v < e) {
          e = v;
        } else if (v - e > threshold) {
          sum += (r - e) * (r - e);
          r = e;
          e = v;
          dir = 1;
        }
      }
    }
    started = true;
    return sum;
  }
};

}  // namespace vbelt::dynamics::detail
