#include "models/plant/step_response.hpp"

#include <Eigen/Core>
#include <unsupported/Eigen/MatrixFunctions>

#include <algorithm>
#include <cmath>

#include "models/plant/root_locus.hpp"

namespace bcisim::plant {

StepResponse step_response(const TransferFunction& tf, double t_end_s, double dt_s) {
  StepResponse r;
  if (!tf.is_valid() || !tf.is_proper()) {
    r.error = "step_response needs a proper transfer function with a non-zero denominator";
    return r;
  }
  if (!(t_end_s > 0.0) || !(dt_s > 0.0) || dt_s > t_end_s || !std::isfinite(t_end_s)) {
    r.error = "step_response needs t_end > 0 and 0 < dt <= t_end";
    return r;
  }
  const TransferFunction g = tf.normalized();
  const Polynomial& den = g.denominator();
  const int n = degree(den);
  Polynomial num = Polynomial::Zero(n + 1);
  num.head(g.numerator().size()) = g.numerator();
  const double d = num[n];                       // direct feed-through b_n (den is monic)
  const auto steps = static_cast<long>(std::llround(t_end_s / dt_s));
  r.time_s.reserve(static_cast<std::size_t>(steps + 1));
  r.output.reserve(static_cast<std::size_t>(steps + 1));
  if (n == 0) {
    for (long k = 0; k <= steps; ++k) {
      r.time_s.push_back(static_cast<double>(k) * dt_s);
      r.output.push_back(d);
    }
    r.ok = true;
    return r;
  }
  // Controllable canonical form: x' = A x + B u, y = C x + D u with the monic denominator in the
  // last row of A and C_i = b_i - D a_i (strictly proper remainder).
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(n + 1, n + 1);
  for (int i = 0; i + 1 < n; ++i) m(i, i + 1) = 1.0;
  for (int j = 0; j < n; ++j) m(n - 1, j) = -den[j];
  m(n - 1, n) = 1.0;   // B = e_n, stored in the augmented column
  Eigen::RowVectorXd c(n);
  for (int j = 0; j < n; ++j) c[j] = num[j] - d * den[j];
  const Eigen::MatrixXd e = (m * dt_s).exp();
  const Eigen::MatrixXd ad = e.topLeftCorner(n, n);
  const Eigen::VectorXd bd = e.topRightCorner(n, 1);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  for (long k = 0; k <= steps; ++k) {
    r.time_s.push_back(static_cast<double>(k) * dt_s);
    // y(0) is the value just after the step is applied: D (x(0) = 0).
    r.output.push_back(c.dot(x) + d);
    x = ad * x + bd;
  }
  r.ok = true;
  return r;
}

namespace {

// Time where the samples (t0, y0) -> (t1, y1) cross `level`, linear interpolation.
double crossing_time(double t0, double y0, double t1, double y1, double level) {
  if (y1 == y0) return t1;
  return t0 + (level - y0) * (t1 - t0) / (y1 - y0);
}

}  // namespace

StepMetrics step_metrics(const TransferFunction& tf, const StepResponse& response) {
  StepMetrics m;
  if (!response.ok || response.output.empty()) return m;
  m.t_end_s = response.time_s.back();
  if (!tf.is_valid() || max_real_part(tf.poles()) >= 0.0) return m;
  const auto& t = response.time_s;
  const auto& y = response.output;
  const std::size_t n = y.size();
  for (double v : y) {
    if (!std::isfinite(v)) return m;
  }
  m.stable = true;
  m.final_value = tf.dc_gain();
  const double f = m.final_value;
  const double af = std::abs(f);

  // Peak (in the direction of the final value).
  std::size_t ip = 0;
  for (std::size_t k = 1; k < n; ++k) {
    if ((f >= 0.0 ? y[k] > y[ip] : y[k] < y[ip])) ip = k;
  }
  m.peak_value = y[ip];
  m.peak_time_s = t[ip];
  if (af > 0.0) m.peak_overshoot_pct = std::max(0.0, 100.0 * (y[ip] - f) / f);

  // Rise time 10 % -> 90 % of the final value, first crossings.
  if (af > 0.0) {
    double t10 = -1.0;
    double t90 = -1.0;
    for (std::size_t k = 1; k < n && t90 < 0.0; ++k) {
      const double a = y[k - 1] / f;
      const double b = y[k] / f;
      if (t10 < 0.0 && a < 0.1 && b >= 0.1) t10 = crossing_time(t[k - 1], a, t[k], b, 0.1);
      if (t90 < 0.0 && a < 0.9 && b >= 0.9) t90 = crossing_time(t[k - 1], a, t[k], b, 0.9);
    }
    if (t10 >= 0.0 && t90 >= 0.0) m.rise_time_10_90_s = t90 - t10;
  }

  // Settling: last sample outside the ±2 % band around the final value.
  const double band = 0.02 * af;
  std::size_t last_out = n;   // n = never outside
  for (std::size_t k = n; k-- > 0;) {
    if (std::abs(y[k] - f) > band) { last_out = k; break; }
  }
  if (last_out == n) {
    m.settling_time_2pct_s = 0.0;
    m.settled = true;
  } else if (last_out == n - 1) {
    m.settling_time_2pct_s = m.t_end_s;
    m.settled = false;
  } else {
    const double e0 = std::abs(y[last_out] - f);
    const double e1 = std::abs(y[last_out + 1] - f);
    m.settling_time_2pct_s = crossing_time(t[last_out], e0, t[last_out + 1], e1, band);
    m.settled = true;
  }

  m.steady_state_error = std::abs(1.0 - y.back());
  m.steady_state_error_pct = 100.0 * m.steady_state_error;
  return m;
}

StepMetrics step_metrics(const TransferFunction& tf, double t_end_s, double dt_s) {
  return step_metrics(tf, step_response(tf, t_end_s, dt_s));
}

}  // namespace bcisim::plant
