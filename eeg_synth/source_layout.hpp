#pragma once
// Where the simulated sources sit: equivalent dipoles in the unit-sphere head (coordinates as in
// montage.hpp: x right, y nose, z up; positions in head radii). Eccentricities of 0.55-0.8 are
// effective values for a homogeneous sphere (see head_model.hpp: deeper than the cortex, which
// stands in for the skull's smearing, Berg and Scherg 1994). Orientations are radial unless the
// anatomy says otherwise; radial dipoles put the maximum right above the source, which is the
// textbook topography of each component (Pz for the P300, Oz/O1/O2 for the SSVEP, C3/C4 for
// mu over the hand area).
#include <Eigen/Core>

#include <array>
#include <vector>

#include "eeg_synth/head_model.hpp"
#include "engine/kernel/random.hpp"

namespace bcisim::eeg {

enum class Hemisphere { kLeft = 0, kRight = 1 };
// Foci along the motor strip, lateral to medial as in the homunculus (Penfield and Rasmussen
// 1950): fingers, hand, elbow, shoulder. Paper 3 classifies finger/elbow/shoulder of each side.
enum class MotorFocus { kFinger = 0, kHand = 1, kElbow = 2, kShoulder = 3 };
constexpr int kMotorFoci = 4;

// A radial dipole at inclination theta (deg from the vertex), azimuth phi (deg from +x towards
// the nose), eccentricity (head radii).
Dipole radial_dipole(double theta_deg, double phi_deg, double eccentricity);

std::vector<Dipole> ssvep_dipoles();                 // left and right primary visual cortex
std::vector<Dipole> alpha_dipoles(Hemisphere side);  // parieto-occipital alpha generator
std::vector<Dipole> motor_focus_dipoles(Hemisphere side, MotorFocus focus);
std::vector<Dipole> p300_dipoles();                  // parietal midline (P3b)
std::vector<Dipole> errp_dipoles();                  // fronto-central midline (ACC projection)
std::vector<Dipole> eye_dipoles();                   // corneo-retinal dipoles of both eyes
std::vector<Dipole> temporalis_dipoles(Hemisphere side);  // temporalis muscle under T7/T8
// Background: count dipoles spread over the head (icosahedron directions under a random
// rotation, random eccentricity and orientation) drawn from the subject's anatomy stream, so
// that the 1/f background is spatially correlated between neighbouring electrodes.
std::vector<Dipole> background_dipoles(kernel::RandomStream& anatomy, int count);

}  // namespace bcisim::eeg
