#pragma once
// Test-only spectral estimation, written independently of the code under test: radix-2 FFT and
// Welch's averaged periodogram (Hann window, 50 % overlap, one-sided, units^2 / Hz).

#include <Eigen/Core>
#include <cmath>
#include <complex>
#include <numbers>
#include <vector>

namespace mindstep::eeg::test {

inline void fft_in_place(std::vector<std::complex<double>>& a) {
  const std::size_t n = a.size();
  for (std::size_t i = 1, j = 0; i < n; ++i) {
    std::size_t bit = n >> 1;
    for (; j & bit; bit >>= 1) j ^= bit;
    j ^= bit;
    if (i < j) std::swap(a[i], a[j]);
  }
  for (std::size_t len = 2; len <= n; len <<= 1) {
    const double ang = -2 * std::numbers::pi / static_cast<double>(len);
    const std::complex<double> wl(std::cos(ang), std::sin(ang));
    for (std::size_t i = 0; i < n; i += len) {
      std::complex<double> w(1);
      for (std::size_t k = 0; k < len / 2; ++k) {
        const auto u = a[i + k];
        const auto v = a[i + k + len / 2] * w;
        a[i + k] = u + v;
        a[i + k + len / 2] = u - v;
        w *= wl;
      }
    }
  }
}

struct Psd {
  double df = 0;
  std::vector<double> p;  // p[k] at frequency k * df
  double at(double hz) const { return p[static_cast<std::size_t>(std::lround(hz / df))]; }
  double band_power(double lo, double hi) const {  // integral over [lo, hi]
    double s = 0;
    for (auto k = static_cast<std::size_t>(std::ceil(lo / df)); k * df <= hi && k < p.size(); ++k) {
      s += p[k] * df;
    }
    return s;
  }
  double band_mean(double lo, double hi) const { return band_power(lo, hi) / (hi - lo); }
};

/// nfft must be a power of two.
inline Psd welch(const Eigen::VectorXd& x, double fs, std::size_t nfft) {
  std::vector<double> win(nfft);
  double wss = 0;
  for (std::size_t i = 0; i < nfft; ++i) {
    win[i] = 0.5 - 0.5 * std::cos(2 * std::numbers::pi * i / nfft);
    wss += win[i] * win[i];
  }
  Psd out;
  out.df = fs / nfft;
  out.p.assign(nfft / 2 + 1, 0.0);
  std::size_t segments = 0;
  std::vector<std::complex<double>> buf(nfft);
  for (std::size_t start = 0; start + nfft <= static_cast<std::size_t>(x.size());
       start += nfft / 2) {
    double mean = 0;
    for (std::size_t i = 0; i < nfft; ++i) mean += x(static_cast<Eigen::Index>(start + i));
    mean /= nfft;
    for (std::size_t i = 0; i < nfft; ++i) {
      buf[i] = (x(static_cast<Eigen::Index>(start + i)) - mean) * win[i];
    }
    fft_in_place(buf);
    for (std::size_t k = 0; k <= nfft / 2; ++k) {
      const double scale = (k == 0 || k == nfft / 2) ? 1.0 : 2.0;
      out.p[k] += scale * std::norm(buf[k]) / (fs * wss);
    }
    ++segments;
  }
  for (double& v : out.p) v /= static_cast<double>(segments);
  return out;
}

}  // namespace mindstep::eeg::test
