#include "decoder/bandpass_filter.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "eeg/eeg_limits.h"

namespace mindstep::decoder {
namespace {

using Complex = std::complex<double>;

void validate(const BandpassConfig& c, double fs) {
  eeg::check_sample_rate(fs, "band-pass: sample rate");
  std::ostringstream err;
  if (!(c.low_hz > 0) || !(c.high_hz > c.low_hz) || !(c.high_hz < fs / 2)) {
    err << "band-pass: band must satisfy 0 < low_hz < high_hz < rate/2 = " << fs / 2
        << " Hz, got low_hz=" << c.low_hz << " high_hz=" << c.high_hz;
  } else if (c.order < 1 || c.order > 10) {
    err << "band-pass: order must be in 1..10, got " << c.order;
  } else {
    return;
  }
  throw std::invalid_argument(err.str());
}

Complex section_response(const Biquad& s, Complex z_inv) {
  return (s.b0 + z_inv * (s.b1 + z_inv * s.b2)) / (1.0 + z_inv * (s.a1 + z_inv * s.a2));
}

}  // namespace

std::vector<Biquad> design_butterworth_bandpass(const BandpassConfig& config, double fs) {
  validate(config, fs);
  const double pi = std::numbers::pi;
  const int n = config.order;
  // Normalised bilinear transform s = (z - 1) / (z + 1): analog frequency w = tan(pi f / fs).
  const double wl = std::tan(pi * config.low_hz / fs);
  const double wh = std::tan(pi * config.high_hz / fs);
  const double w0sq = wl * wh;
  const double bw = wh - wl;

  // Low-pass prototype poles on the left unit half circle, mapped by s_lp = (s^2 + w0^2) / (B s):
  // each prototype pole p gives the two band-pass poles solving s^2 - p B s + w0^2 = 0.
  std::vector<Complex> upper;  // poles with Im > 0 (their conjugates are implied)
  std::vector<double> real_poles;
  for (int k = 0; k < n; ++k) {
    const Complex p = std::polar(1.0, pi * (2.0 * k + n + 1.0) / (2.0 * n));
    const Complex disc = std::sqrt(p * p * bw * bw - 4.0 * w0sq);
    for (const Complex s : {(p * bw + disc) / 2.0, (p * bw - disc) / 2.0}) {
      if (std::abs(s.imag()) <= 1e-12 * std::abs(s)) {
        real_poles.push_back(s.real());
      } else if (s.imag() > 0) {
        upper.push_back(s);
      }
    }
  }
  std::sort(real_poles.begin(), real_poles.end());
  // The zeros: n at s = 0 (z = 1) and n at infinity (z = -1), one of each per section.
  std::vector<Biquad> sections;
  auto to_z = [](Complex s) { return (1.0 + s) / (1.0 - s); };
  for (const Complex s : upper) {
    const Complex z = to_z(s);
    sections.push_back({1.0, 0.0, -1.0, -2.0 * z.real(), std::norm(z)});
  }
  for (std::size_t i = 0; i + 1 < real_poles.size(); i += 2) {
    const double za = to_z(real_poles[i]).real();
    const double zb = to_z(real_poles[i + 1]).real();
    sections.push_back({1.0, 0.0, -1.0, -(za + zb), za * zb});
  }
  if (static_cast<int>(sections.size()) != n) {
    throw std::logic_error("band-pass design produced an unexpected number of sections");
  }
  // Unit gain per section at the centre frequency, so the cascade has unit gain there.
  const double f0 = fs / pi * std::atan(std::sqrt(w0sq));
  const Complex z_inv = std::polar(1.0, -2.0 * pi * f0 / fs);
  for (Biquad& s : sections) {
    const double g = 1.0 / std::abs(section_response(s, z_inv));
    s.b0 *= g;
    s.b1 *= g;
    s.b2 *= g;
  }
  return sections;
}

double butterworth_bandpass_magnitude(const BandpassConfig& config, double fs, double f) {
  validate(config, fs);
  const double pi = std::numbers::pi;
  const double wl = std::tan(pi * config.low_hz / fs);
  const double wh = std::tan(pi * config.high_hz / fs);
  const double w = std::tan(pi * f / fs);
  const double r = (w * w - wl * wh) / ((wh - wl) * w);
  return 1.0 / std::sqrt(1.0 + std::pow(r * r, config.order));
}

double cascade_magnitude(const std::vector<Biquad>& sections, double fs, double f) {
  const Complex z_inv = std::polar(1.0, -2.0 * std::numbers::pi * f / fs);
  Complex h = 1.0;
  for (const Biquad& s : sections) h *= section_response(s, z_inv);
  return std::abs(h);
}

BandpassFilter::BandpassFilter(const BandpassConfig& config, double fs, std::size_t n_channels)
    : sections_(design_butterworth_bandpass(config, fs)), n_channels_(n_channels) {
  eeg::check_channel_count(n_channels, "band-pass: n_channels");
  state_.assign(sections_.size() * 2 * n_channels, 0.0);
}

void BandpassFilter::process_sample(double* x) {
  const std::size_t nc = n_channels_;
  double* state = state_.data();
  for (const Biquad& s : sections_) {
    double* s1 = state;
    double* s2 = state + nc;
    for (std::size_t c = 0; c < nc; ++c) {
      const double in = x[c];
      const double out = s.b0 * in + s1[c];
      s1[c] = s.b1 * in - s.a1 * out + s2[c];
      s2[c] = s.b2 * in - s.a2 * out;
      x[c] = out;
    }
    state += 2 * nc;
  }
}

void BandpassFilter::reset() { std::fill(state_.begin(), state_.end(), 0.0); }

}  // namespace mindstep::decoder
