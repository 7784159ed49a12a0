#include "decoder/resampler.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <sstream>
#include <stdexcept>

#include "eeg/eeg_limits.h"

namespace mindstep::decoder {
namespace {

double bessel_i0(double x) {
  // Power series; converges fast for the beta range used here (< 20).
  double sum = 1.0, term = 1.0;
  for (int k = 1; k < 200; ++k) {
    term *= (x / (2.0 * k)) * (x / (2.0 * k));
    sum += term;
    if (term < 1e-17 * sum) break;
  }
  return sum;
}

std::int64_t integer_rate(double rate, const char* what) {
  const double r = std::round(rate);
  if (!(rate > 0) || !std::isfinite(rate) || std::abs(rate - r) > 1e-9 * r || r < 1) {
    std::ostringstream err;
    err << "resampler: " << what << " rate must be a positive integer number of Hz, got " << rate;
    throw std::invalid_argument(err.str());
  }
  return static_cast<std::int64_t>(r);
}

RationalRatio checked_ratio(double in_rate_hz, double out_rate_hz) {
  eeg::check_sample_rate(in_rate_hz, "resampler: input rate");
  eeg::check_sample_rate(out_rate_hz, "resampler: output rate");
  return reduced_ratio(in_rate_hz, out_rate_hz);
}

}  // namespace

RationalRatio reduced_ratio(double in_rate_hz, double out_rate_hz) {
  const std::int64_t in = integer_rate(in_rate_hz, "input");
  const std::int64_t out = integer_rate(out_rate_hz, "output");
  const std::int64_t g = std::gcd(in, out);
  return {out / g, in / g};
}

Resampler::Resampler(const ResamplerConfig& config, double in_rate_hz, double out_rate_hz,
                     std::size_t n_channels)
    : ratio_(checked_ratio(in_rate_hz, out_rate_hz)), n_channels_(n_channels) {
  eeg::check_channel_count(n_channels, "resampler: n_channels");
  if (!(config.passband_fraction > 0 && config.passband_fraction < 1)) {
    throw std::invalid_argument("resampler: passband_fraction must be in (0, 1), got " +
                                std::to_string(config.passband_fraction));
  }
  if (!(config.attenuation_db >= 20 && config.attenuation_db <= 200)) {
    throw std::invalid_argument("resampler: attenuation_db must be in [20, 200], got " +
                                std::to_string(config.attenuation_db));
  }
  const double pi = std::numbers::pi;
  const std::int64_t L = ratio_.up;
  const std::int64_t M = ratio_.down;
  const double f_up = static_cast<double>(L) * in_rate_hz;  // rate the prototype runs at
  const double f_stop = 0.5 * std::min(in_rate_hz, out_rate_hz);
  const double f_pass = config.passband_fraction * f_stop;
  const double a = config.attenuation_db;

  // Kaiser's formulas for beta and length (Oppenheim & Schafer 7.6).
  const double beta = a > 50
                          ? 0.1102 * (a - 8.7)
                          : (a >= 21 ? 0.5842 * std::pow(a - 21, 0.4) + 0.07886 * (a - 21) : 0.0);
  const double dw = 2.0 * pi * (f_stop - f_pass) / f_up;
  const double wanted_taps = std::ceil((a - 8.0) / (2.285 * dw)) + 1;
  if (!(wanted_taps <= static_cast<double>(kMaxTaps))) {
    std::ostringstream err;
    err << "resampler: " << in_rate_hz << " Hz -> " << out_rate_hz << " Hz (ratio " << L << "/" << M
        << ") with passband_fraction " << config.passband_fraction << " and attenuation_db " << a
        << " needs a " << wanted_taps << "-tap anti-alias filter, more than the " << kMaxTaps
        << " allowed (use a rate with a simpler ratio to the output rate, or a lower "
           "passband_fraction or attenuation_db)";
    throw std::invalid_argument(err.str());
  }
  std::size_t n_taps = static_cast<std::size_t>(wanted_taps);
  if (n_taps % 2 == 0) ++n_taps;  // odd length: integer delay at the up-sampled rate
  const double centre = 0.5 * static_cast<double>(n_taps - 1);
  const double fc = 0.5 * (f_pass + f_stop) / f_up;  // cycles per up-sampled sample
  taps_.resize(n_taps);
  const double i0_beta = bessel_i0(beta);
  for (std::size_t k = 0; k < n_taps; ++k) {
    const double t = static_cast<double>(k) - centre;
    const double sinc = t == 0 ? 2.0 * fc : std::sin(2.0 * pi * fc * t) / (pi * t);
    const double u = t / centre;
    taps_[k] = sinc * bessel_i0(beta * std::sqrt(std::max(0.0, 1.0 - u * u))) / i0_beta;
  }
  const double dc = std::accumulate(taps_.begin(), taps_.end(), 0.0);
  for (double& h : taps_) h /= dc;
  delay_s_ = centre / f_up;

  taps_per_phase_ = (n_taps + static_cast<std::size_t>(L) - 1) / static_cast<std::size_t>(L);
  const std::size_t T = taps_per_phase_;
  phases_.assign(static_cast<std::size_t>(L) * T, 0.0);
  for (std::int64_t p = 0; p < L; ++p) {
    for (std::size_t j = 0; j < T; ++j) {
      const std::size_t k = static_cast<std::size_t>(p) + j * static_cast<std::size_t>(L);
      if (k < n_taps) phases_[static_cast<std::size_t>(p) * T + (T - 1 - j)] = L * taps_[k];
    }
  }
  max_out_per_in_ = static_cast<int>((L + M - 1) / M);
  history_.assign(2 * T * n_channels, 0.0);
}

int Resampler::push(const double* x, double* out) {
  const std::size_t nc = n_channels_;
  const std::size_t T = taps_per_phase_;
  std::copy(x, x + nc, history_.data() + head_ * nc);
  std::copy(x, x + nc, history_.data() + (head_ + T) * nc);
  head_ = head_ + 1 == T ? 0 : head_ + 1;
  // Rows head_ .. head_+T-1 of the doubled buffer now hold the last T inputs, oldest first.
  const double* rows = history_.data() + head_ * nc;
  int produced = 0;
  while (r_ < ratio_.up) {
    const double* g = phases_.data() + static_cast<std::size_t>(r_) * T;
    double* y = out + static_cast<std::size_t>(produced) * nc;
    std::fill(y, y + nc, 0.0);
    for (std::size_t i = 0; i < T; ++i) {
      const double gi = g[i];
      const double* row = rows + i * nc;
      for (std::size_t c = 0; c < nc; ++c) y[c] += gi * row[c];
    }
    ++produced;
    r_ += ratio_.down;
  }
  r_ -= ratio_.up;
  return produced;
}

std::int64_t Resampler::skip(std::int64_t n) {
  if (n <= 0) return 0;
  // Outputs m with m*down in [i*up, (i+n)*up) relative to the current input i: r_ tracks the
  // first one; count them in closed form.
  const std::int64_t L = ratio_.up, M = ratio_.down;
  const std::int64_t span = n * L;  // up-sampled positions covered
  std::int64_t count = 0;
  if (r_ < span) count = (span - r_ + M - 1) / M;
  r_ += count * M - span;
  return count;
}

void Resampler::reset() {
  std::fill(history_.begin(), history_.end(), 0.0);
  head_ = 0;
  r_ = 0;
}

}  // namespace mindstep::decoder
