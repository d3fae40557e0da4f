#pragma once
// Forward model: current dipoles in a homogeneous conducting sphere, seen by scalp electrodes
// against a reference (DESIGN.md, "EEG model").
//
// Choice. Every brain and physiological source of bcisim reaches the channels through this one
// model: the closed-form surface potential of a current dipole in a homogeneous sphere with an
// insulating exterior (Frank 1952, J. Appl. Phys. 23:1225; Brody, Terry and Ideker 1973; the
// closed form as in Zhang 1995, Phys. Med. Biol. 40:335, and Mosher, Leahy and Lewis 1999,
// IEEE TBME 46:245):
//   V(r) = 1/(4 pi sigma) q . [ 2 d/|d|^3 + (r |d| + R d) / (R |d| (R |d| + R^2 - r.r0)) ],
// d = r - r0, |r| = R. It is exact for its geometry, costs a few flops per electrode and is the
// standard building block of multi-shell approximations: Berg and Scherg (1994, IEEE TBME
// 41:4) showed that a 3- or 4-shell sphere is reproduced within about 1 % by homogeneous-sphere
// dipoles with modified eccentricity and magnitude. bcisim does not need absolute skull
// conductivity: each source's moment is calibrated so that it produces its configured
// amplitude in microvolts (see normalise_to_peak), so the skull's main effect - spatial
// smearing - is represented by placing sources at an effective eccentricity of about 0.55-0.8
// head radii (deeper than the cortex), which is what the Berg-Scherg fit does.
//
// The gains are computed once per (source, montage, reference) when a generator is built; the
// hot path only multiplies a precomputed gain matrix.
#include <Eigen/Core>

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "eeg_synth/montage.hpp"

namespace bcisim::eeg {

// A current dipole. position in units of the head radius (inside the unit sphere, |r| < 1),
// moment in A*m (direction times strength).
struct Dipole {
  Eigen::Vector3d position;
  Eigen::Vector3d moment;
};

// Reference of the recorded potentials. Paper 1 (Section V.A) references to linked ears A1/A2,
// paper 3 (Section 3.2) to the left ear; average reference is the usual offline choice.
enum class ReferenceKind { kLinkedEars, kAverage, kElectrode };
struct ReferenceSpec {
  ReferenceKind kind = ReferenceKind::kLinkedEars;
  std::string electrode;  // for kElectrode (e.g. "A1")
};

class SphereHeadModel {
 public:
  static constexpr double kDefaultRadiusM = 0.09;             // adult head, about 9 cm
  static constexpr double kDefaultConductivitySPerM = 0.33;   // brain / scalp, S/m
  explicit SphereHeadModel(double radius_m = kDefaultRadiusM,
                           double conductivity_s_per_m = kDefaultConductivitySPerM);
  // Potential in volts at the electrode on the sphere (unit direction) from the dipole.
  double potential_v(const Eigen::Vector3d& electrode_unit, const Dipole& dipole) const;
  double radius_m() const { return radius_m_; }

 private:
  double radius_m_;
  double conductivity_s_per_m_;
};

// Unreferenced potentials (volts) of a set of dipoles sharing one time course, at each electrode.
Eigen::VectorXd electrode_potentials_v(const SphereHeadModel& head, std::span<const Eigen::Vector3d> electrodes,
                                       std::span<const Dipole> dipoles);

// Re-references unreferenced potentials of the montage's channels. For linked ears and for a
// reference electrode that is not a channel, the reference site's potential is computed from
// the same dipoles, so pass them. Average reference averages over the montage's channels.
Eigen::VectorXd referenced_gains(const SphereHeadModel& head, const Montage& montage, std::span<const Dipole> dipoles,
                                 const ReferenceSpec& reference);

// Factor k (1/V) such that k times the dipoles' referenced potentials (V) has a peak |value| of
// 1 over every known electrode (known_electrode_names()) with the linked-ears reference; a gain
// k * v multiplied by an amplitude in microvolts gives microvolts. A source's configured
// amplitude is therefore "microvolts at its strongest electrode, linked-ears reference", a
// property of the subject's source that does not depend on the montage or reference chosen.
double peak_normalisation_uv(const SphereHeadModel& head, std::span<const Dipole> dipoles);
// The same, but with the amplitude defined at one named electrode (linked ears) instead of at the
// strongest one.
double normalisation_at_uv(const SphereHeadModel& head, std::span<const Dipole> dipoles, std::string_view electrode);

}  // namespace bcisim::eeg
