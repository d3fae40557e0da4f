#include "models/dsp/iir_design.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "models/dsp/analog_prototypes.hpp"
#include "models/dsp/zpk_to_sos.hpp"
#include "models/dsp/zpk_transforms.hpp"

namespace bcisim::dsp {
namespace {

// scipy designs at a normalised rate of 2 (Nyquist = 1) whatever fs is; doing the same keeps the
// warped frequencies, and hence the coefficients, equal to scipy's up to rounding.
constexpr double kNormalisedFs = 2.0;

double prewarp(double f_hz, double fs_hz) {
  if (!(f_hz > 0.0) || !(f_hz < fs_hz / 2.0)) {
    throw std::invalid_argument("iir design: edges must satisfy 0 < f < fs/2");
  }
  const double wn = 2.0 * f_hz / fs_hz;  // fraction of Nyquist
  return 2.0 * kNormalisedFs * std::tan(std::numbers::pi * wn / kNormalisedFs);
}

Zpk to_digital(const Zpk& prototype, const BandSpec& band, double fs_hz) {
  Zpk analog;
  switch (band.type) {
    case BandType::kLowpass:
      analog = lowpass_to_lowpass(prototype, prewarp(band.f1_hz, fs_hz));
      break;
    case BandType::kHighpass:
      analog = lowpass_to_highpass(prototype, prewarp(band.f1_hz, fs_hz));
      break;
    case BandType::kBandpass:
    case BandType::kBandstop: {
      if (!(band.f1_hz < band.f2_hz)) throw std::invalid_argument("iir design: need f1 < f2");
      const double w1 = prewarp(band.f1_hz, fs_hz);
      const double w2 = prewarp(band.f2_hz, fs_hz);
      const double bw = w2 - w1;
      const double wo = std::sqrt(w1 * w2);
      analog = band.type == BandType::kBandpass ? lowpass_to_bandpass(prototype, wo, bw)
                                                : lowpass_to_bandstop(prototype, wo, bw);
      break;
    }
  }
  return bilinear(analog, kNormalisedFs);
}

}  // namespace

Zpk design_ellip_zpk(int order_n, double rp_db, double rs_db, const BandSpec& band, double fs_hz) {
  return to_digital(ellip_prototype(order_n, rp_db, rs_db), band, fs_hz);
}

Zpk design_butter_zpk(int order_n, const BandSpec& band, double fs_hz) {
  return to_digital(butter_prototype(order_n), band, fs_hz);
}

Zpk design_cheby1_zpk(int order_n, double rp_db, const BandSpec& band, double fs_hz) {
  return to_digital(cheby1_prototype(order_n, rp_db), band, fs_hz);
}

Sos design_cheby1(int order_n, double rp_db, const BandSpec& band, double fs_hz) {
  return zpk_to_sos(design_cheby1_zpk(order_n, rp_db, band, fs_hz));
}

Sos design_ellip(int order_n, double rp_db, double rs_db, const BandSpec& band, double fs_hz) {
  return zpk_to_sos(design_ellip_zpk(order_n, rp_db, rs_db, band, fs_hz));
}

Sos design_butter(int order_n, const BandSpec& band, double fs_hz) {
  return zpk_to_sos(design_butter_zpk(order_n, band, fs_hz));
}

}  // namespace bcisim::dsp
