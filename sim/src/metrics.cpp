#include "sim/metrics.hpp"

#include <array>
#include <cmath>
#include <complex>
#include <cstddef>
#include <limits>
#include <vector>

namespace sim {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double settling_time(const std::vector<double>& t, const std::vector<double>& y, std::size_t first,
                     double target, double band, double t0) {
  std::size_t last_violation = first;
  bool violated = false;
  for (std::size_t k = first; k < y.size(); ++k) {
    if (std::fabs(y[k] - target) > band) {
      last_violation = k;
      violated = true;
    }
  }
  if (!violated) return 0.0;
  if (last_violation + 1 >= y.size()) return kNaN;
  return t[last_violation + 1] - t0;
}

double first_reach(const std::vector<double>& t, const std::vector<double>& y, std::size_t first,
                   double level, double sign) {
  for (std::size_t k = first; k < y.size(); ++k) {
    if (sign * (y[k] - level) >= 0.0) return t[k];
  }
  return kNaN;
}

// Bartlett's estimate of a spectrum: the periodograms of consecutive segments of kSegment
// samples (the last one zero-padded), summed. 256 samples resolve 0.2 Hz at 50 Hz, fine for a
// split at 5 Hz, and keep the scratch on the stack: a trial allocates nothing for it.
constexpr std::size_t kSegment = 256;

// The twiddle factors of every pass of a kSegment-point transform, pass `len` at
// [len/2 − 1, len − 1): w_k = w_(k−1)·e^(−2πi/len), the recurrence the transform ran in its
// passes before, so the values are the same bit for bit; computed once, not per segment.
using Twiddles = std::array<std::complex<double>, kSegment - 1>;
const Twiddles& twiddles() {
  static const Twiddles table = [] {
    Twiddles t;
    for (std::size_t len = 2; len <= kSegment; len <<= 1) {
      const double angle = -2.0 * 3.14159265358979323846 / static_cast<double>(len);
      const std::complex<double> step(std::cos(angle), std::sin(angle));
      std::complex<double> w(1.0, 0.0);
      for (std::size_t k = 0; k < len / 2; ++k) {
        t[len / 2 - 1 + k] = w;
        w *= step;
      }
    }
    return t;
  }();
  return table;
}

// In-place radix-2 FFT of kSegment values.
void fft(std::complex<double>* x) {
  constexpr std::size_t n = kSegment;
  for (std::size_t i = 1, j = 0; i < n; ++i) {
    std::size_t bit = n >> 1;
    for (; (j & bit) != 0; bit >>= 1) j ^= bit;
    j ^= bit;
    if (i < j) std::swap(x[i], x[j]);
  }
  const Twiddles& tw = twiddles();
  for (std::size_t len = 2; len <= n; len <<= 1) {
    const std::complex<double>* w = &tw[len / 2 - 1];
    for (std::size_t i = 0; i < n; i += len) {
      for (std::size_t k = 0; k < len / 2; ++k) {
        const std::complex<double> a = x[i + k], b = x[i + k + len / 2] * w[k];
        x[i + k] = a + b;
        x[i + k + len / 2] = a - b;
      }
    }
  }
}

struct BandPower {
  double total = 0.0, high = 0.0;
  void add_segment(std::array<std::complex<double>, kSegment>& x, std::size_t filled,
                   double sample_period_s, double split_hz) {
    for (std::size_t k = filled; k < kSegment; ++k) x[k] = 0.0;
    fft(x.data());
    for (std::size_t k = 1; k <= kSegment / 2; ++k) {  // one side; the mirror bins are equal
      const double p = std::norm(x[k]);
      total += p;
      if (static_cast<double>(k) / (static_cast<double>(kSegment) * sample_period_s) > split_hz)
        high += p;
    }
  }
};

}  // namespace

void compute_effort(const std::vector<double>& u1, const std::vector<double>& u2,
                    const std::vector<int>& forced, double sample_period_s, Metrics& m) {
  auto in_charge = [&](std::size_t k) { return forced.empty() || forced[k] == 0; };
  double variation = 0.0, sum = 0.0, sum_sq = 0.0, delta_sq = 0.0;
  std::size_t samples = 0, deltas = 0;
  for (std::size_t k = 0; k < u1.size(); ++k) {
    if (!in_charge(k)) continue;
    const double d = u1[k] - u2[k];
    sum += d;
    sum_sq += d * d;
    ++samples;
    if (k > 0 && in_charge(k - 1)) {
      variation += std::fabs(u1[k] - u1[k - 1]) + std::fabs(u2[k] - u2[k - 1]);
      const double step = d - (u1[k - 1] - u2[k - 1]);
      delta_sq += step * step;
      ++deltas;
    }
  }
  m.effort_variation_pct = variation;
  m.effort_rms_pct = samples > 0 ? std::sqrt(sum_sq / static_cast<double>(samples)) : kNaN;
  m.effort_delta_rms_pct = deltas > 0 ? std::sqrt(delta_sq / static_cast<double>(deltas)) : kNaN;

  const double mean = samples > 0 ? sum / static_cast<double>(samples) : 0.0;
  BandPower power;
  std::array<std::complex<double>, kSegment> segment;
  std::size_t filled = 0;
  double spread = 0.0;  // Σ(d − mean)², to tell a constant d from rounding
  for (std::size_t k = 0; k < u1.size(); ++k) {
    if (!in_charge(k)) continue;
    const double v = u1[k] - u2[k] - mean;
    spread += v * v;
    segment[filled++] = v;
    if (filled == kSegment) {
      power.add_segment(segment, filled, sample_period_s, kEffortSplitHz);
      filled = 0;
    }
  }
  if (filled > 0) power.add_segment(segment, filled, sample_period_s, kEffortSplitHz);
  const bool varies = spread > 1e-20 * sum_sq && power.total > 0.0;
  m.effort_hf_pct = varies ? 100.0 * power.high / power.total : 0.0;
}

void copy_effort(const Metrics& from, Metrics& to) noexcept {
  to.effort_variation_pct = from.effort_variation_pct;
  to.effort_rms_pct = from.effort_rms_pct;
  to.effort_delta_rms_pct = from.effort_delta_rms_pct;
  to.effort_hf_pct = from.effort_hf_pct;
}

Metrics compute_metrics(const std::vector<double>& t, const std::vector<double>& r,
                        const std::vector<double>& y, const MetricsWindow& w) {
  Metrics m;
  const double ts = w.sample_period_s;
  // A sample belongs to a window when t_k ≥ start (half a sample of slack against rounding).
  const double slack = 0.5 * ts * 1e-6;
  std::size_t n = 0;
  double sum_sq = 0.0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    if (t[k] + slack < w.eval_start_s) continue;
    const double e = r[k] - y[k];
    const double a = std::fabs(e);
    ++n;
    sum_sq += e * e;
    m.iae_deg_s += a * ts;
    m.ise_deg2_s += e * e * ts;
    m.itae_deg_s2 += (t[k] - w.eval_start_s) * a * ts;
    if (a > m.max_abs_error_deg) m.max_abs_error_deg = a;
  }
  m.rmse_deg = n > 0 ? std::sqrt(sum_sq / static_cast<double>(n)) : kNaN;
  for (const double v : y) m.max_abs_angle_deg = std::fmax(m.max_abs_angle_deg, std::fabs(v));
  m.final_abs_error_deg = t.empty() ? kNaN : std::fabs(r.back() - y.back());

  const double t_end = t.empty() ? 0.0 : t.back();
  double sum_y = 0.0, e_min = kNaN, e_max = kNaN;
  std::size_t count = 0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    if (t[k] + slack < t_end - w.steady_window_s + ts) continue;  // the last W/Ts samples
    sum_y += y[k];
    ++count;
    const double e = r[k] - y[k];
    e_min = std::fmin(e_min, e);  // fmin/fmax skip the NaN start
    e_max = std::fmax(e_max, e);
  }
  m.steady_state_error_signed_deg =
      count > 0 ? w.move_to_deg - sum_y / static_cast<double>(count) : kNaN;
  m.steady_state_error_deg = std::fabs(m.steady_state_error_signed_deg);
  m.final_max_abs_error_deg = count > 0 ? std::fmax(std::fabs(e_min), std::fabs(e_max)) : kNaN;
  m.final_peak_to_peak_deg = count > 0 ? e_max - e_min : kNaN;

  const double delta = w.move_to_deg - w.move_from_deg;
  if (delta == 0.0 || t.empty()) {
    m.overshoot_pct = m.settling_time_2pct_s = m.settling_time_5pct_s = m.rise_time_s = kNaN;
    return m;
  }
  std::size_t first = 0;
  while (first < t.size() && t[first] + slack < w.move_start_s) ++first;
  const double sign = delta > 0.0 ? 1.0 : -1.0;
  double peak_excess = 0.0;
  for (std::size_t k = first; k < y.size(); ++k) {
    const double excess = sign * (y[k] - w.move_to_deg);
    if (excess > peak_excess) peak_excess = excess;
  }
  m.overshoot_pct = 100.0 * peak_excess / std::fabs(delta);
  m.settling_time_2pct_s =
      settling_time(t, y, first, w.move_to_deg, 0.02 * std::fabs(delta), w.move_start_s);
  m.settling_time_5pct_s =
      settling_time(t, y, first, w.move_to_deg, 0.05 * std::fabs(delta), w.move_start_s);
  const double t10 = first_reach(t, y, first, w.move_from_deg + 0.1 * delta, sign);
  const double t90 = first_reach(t, y, first, w.move_from_deg + 0.9 * delta, sign);
  m.rise_time_s = t90 - t10;
  return m;
}

}  // namespace sim
