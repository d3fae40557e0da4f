#include "engine/kernel/units.hpp"
#include "eeg_synth/source_layout.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <numbers>

namespace bcisim::eeg {
namespace {
constexpr double kDeg = kernel::kDegToRad;

Eigen::Vector3d direction(double theta_deg, double phi_deg) {
  const double t = theta_deg * kDeg, p = phi_deg * kDeg;
  return {std::sin(t) * std::cos(p), std::sin(t) * std::sin(p), std::cos(t)};
}
double side_phi(Hemisphere side) { return side == Hemisphere::kLeft ? 180.0 : 0.0; }

Eigen::Vector3d random_unit(kernel::RandomStream& rng) {
  for (;;) {
    // One draw per statement: the order of a call's arguments is unspecified (GCC evaluated
    // `v(rng.normal(), rng.normal(), rng.normal())` right to left, clang left to right, and
    // every EEG sample differed between the builds). z, y, x is the order GCC used, so the
    // figures measured before the fix still hold.
    const double z = rng.normal();
    const double y = rng.normal();
    const double x = rng.normal();
    const Eigen::Vector3d v(x, y, z);
    const double n = v.norm();
    if (n > 1e-6) return v / n;
  }
}
}  // namespace

Dipole radial_dipole(double theta_deg, double phi_deg, double eccentricity) {
  const Eigen::Vector3d u = direction(theta_deg, phi_deg);
  return {u * eccentricity, u};
}

std::vector<Dipole> ssvep_dipoles() {
  // V1 around the calcarine sulcus, just above the inion: below the Oz level, either side.
  return {radial_dipole(100.0, 258.0, 0.75), radial_dipole(100.0, 282.0, 0.75)};
}

std::vector<Dipole> alpha_dipoles(Hemisphere side) {
  return {radial_dipole(72.0, side == Hemisphere::kLeft ? 240.0 : 300.0, 0.65)};
}

std::vector<Dipole> motor_focus_dipoles(Hemisphere side, MotorFocus focus) {
  // Inclination from the vertex along the C3-Cz (C4-Cz) line: C3/C4 are at 45 deg (hand area),
  // fingers more lateral, elbow and shoulder more medial.
  static constexpr std::array<double, kMotorFoci> kTheta = {52.0, 45.0, 33.0, 22.0};
  return {radial_dipole(kTheta[static_cast<int>(focus)], side_phi(side), 0.7)};
}

// The P3b is broadly distributed over the midline with a parietal maximum and about half of it
// at Fz (Polich 2007): a parietal generator plus a central one sharing its time course.
// Linked-ears gains relative to Pz: Fz 0.47, Cz 0.76, CPz 0.90, Pz 1, P3/P4 0.35, O1/O2 0.14.
// (Before the realism review of the decoders the central dipole had 0.3 of the parietal moment and the parietal one sat at
// 35 deg, which gave Fz 0.20 and Cz 0.54 of Pz - not the "about half at Fz" stated here.)
std::vector<Dipole> p300_dipoles() {
  return {radial_dipole(40.0, 270.0, 0.55), radial_dipole(20.0, 90.0, 0.45)};
}

std::vector<Dipole> errp_dipoles() { return {radial_dipole(20.0, 90.0, 0.6)}; }

std::vector<Dipole> eye_dipoles() {
  // The cornea is positive; during a blink the lid sliding over it acts as a mostly vertical
  // dipole at the eyes (the vertical-EOG generator, Matsuo et al. 1975; Iwasaki et al. 2005),
  // just below the Fp line, pointing up and slightly forward.
  const Eigen::Vector3d orient = Eigen::Vector3d(0.0, 0.35, 0.94).normalized();
  return {{Eigen::Vector3d(-0.32, 0.88, -0.25), orient}, {Eigen::Vector3d(0.32, 0.88, -0.25), orient}};
}

std::vector<Dipole> temporalis_dipoles(Hemisphere side) {
  const double sx = side == Hemisphere::kLeft ? -1.0 : 1.0;
  // The temporalis fans over the temple above the ear: at the T7/T8 level, slightly anterior.
  const Eigen::Vector3d pos(0.9 * sx, 0.15, 0.0);
  return {{pos, pos.normalized()}};
}

std::vector<Dipole> background_dipoles(kernel::RandomStream& anatomy, int count) {
  // Icosahedron vertices (12 nearly uniform directions), then golden-spiral points beyond 12.
  const double g = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Eigen::Vector3d> dirs = {{0, 1, g}, {0, -1, g}, {0, 1, -g}, {0, -1, -g}, {1, g, 0}, {-1, g, 0},
                                       {1, -g, 0}, {-1, -g, 0}, {g, 0, 1}, {-g, 0, 1}, {g, 0, -1}, {-g, 0, -1}};
  for (int i = 12; i < count; ++i) {
    const double z = 1.0 - 2.0 * (i + 0.5) / count;
    const double phi = 2.0 * std::numbers::pi * i / (g * g);
    dirs.emplace_back(std::sqrt(1.0 - z * z) * std::cos(phi), std::sqrt(1.0 - z * z) * std::sin(phi), z);
  }
  const Eigen::Quaterniond rot = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), random_unit(anatomy));
  std::vector<Dipole> out;
  for (int i = 0; i < count; ++i) {
    Eigen::Vector3d u = (rot * dirs[static_cast<std::size_t>(i)].normalized()).normalized();
    // The brain lies above the lower face: fold sources far below the equator upward.
    if (u.z() < -0.3) u.z() = -u.z() - 0.6;
    u.normalize();
    const double ecc = anatomy.uniform(0.5, 0.75);
    out.push_back({u * ecc, random_unit(anatomy)});
  }
  return out;
}

}  // namespace bcisim::eeg
