#include "eeg_synth/head_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

namespace bcisim::eeg {
namespace {

// Surface potential of a point current source I (A) at r0 in a homogeneous insulated sphere, by
// its Legendre series: V = I/(4 pi sigma) sum_{n>=1} (2n+1)/n b^n / R^(n+1) P_n(cos g)
// (the n = 0 term is a constant that cancels in a dipole). Independent of the closed form.
double monopole_series(const Eigen::Vector3d& r_unit, const Eigen::Vector3d& r0_m, double big_r, double sigma) {
  const double b = r0_m.norm();
  const double x = r_unit.normalized().dot(r0_m) / b;
  double p_prev = 1.0, p = x, sum = 0.0, t = b / big_r;
  double tn = t;
  for (int n = 1; n < 400; ++n) {
    sum += (2.0 * n + 1.0) / n * tn * p;
    const double p_next = ((2.0 * n + 1.0) * x * p - n * p_prev) / (n + 1.0);
    p_prev = p;
    p = p_next;
    tn *= t;
  }
  return sum / (big_r * 4.0 * std::numbers::pi * sigma);
}

double dipole_series(const Eigen::Vector3d& r_unit, const Dipole& d, double big_r, double sigma) {
  // q . grad_{r0} V_monopole by central differences.
  const double h = 1e-6;
  const Eigen::Vector3d r0 = d.position * big_r;
  const Eigen::Vector3d q = d.moment;
  const double qn = q.norm();
  const Eigen::Vector3d u = q / qn;
  return qn * (monopole_series(r_unit, r0 + h * u, big_r, sigma) - monopole_series(r_unit, r0 - h * u, big_r, sigma)) /
         (2.0 * h);
}

TEST(SphereHeadModel, ClosedFormMatchesTheLegendreSeries) {
  const SphereHeadModel head;
  const std::vector<Dipole> dipoles = {
      {Eigen::Vector3d(0.1, -0.3, 0.5), Eigen::Vector3d(0.1, -0.3, 0.5).normalized() * 1e-8},  // radial
      {Eigen::Vector3d(0.1, -0.3, 0.5), Eigen::Vector3d(1.0, 0.0, 0.0) * 1e-8},                // tangential
      {Eigen::Vector3d(-0.5, 0.2, 0.3), Eigen::Vector3d(0.3, 0.4, -0.2) * 1e-8},               // oblique
  };
  for (const auto& d : dipoles) {
    for (const char* e : {"Cz", "O1", "T8", "Fp1", "P3"}) {
      const Eigen::Vector3d r = electrode_position(e);
      const double closed = head.potential_v(r, d);
      const double series = dipole_series(r, d, head.radius_m(), SphereHeadModel::kDefaultConductivitySPerM);
      EXPECT_NEAR(closed, series, 1e-4 * std::abs(series) + 1e-12) << e;
    }
  }
}

TEST(SphereHeadModel, RadialDipoleIsPositiveAboveItAndReferencesBehave) {
  const SphereHeadModel head;
  const std::vector<Dipole> under_pz = {{electrode_position("Pz") * 0.6, electrode_position("Pz")}};
  const std::vector<std::string> names = {"Fz", "Cz", "Pz", "O1"};
  const Montage m = make_montage(names);
  const Eigen::VectorXd ears = referenced_gains(head, m, under_pz, {});
  EXPECT_GT(ears(2), ears(1));
  EXPECT_GT(ears(1), ears(0));
  const Eigen::VectorXd avg = referenced_gains(head, m, under_pz, {ReferenceKind::kAverage, ""});
  EXPECT_NEAR(avg.mean(), 0.0, 1e-12 * avg.cwiseAbs().maxCoeff());
  const Eigen::VectorXd cz = referenced_gains(head, m, under_pz, {ReferenceKind::kElectrode, "Cz"});
  EXPECT_NEAR(cz(1), 0.0, 1e-15);
  // Normalisation: peak over the known electrodes becomes 1.
  const double k = peak_normalisation_uv(head, under_pz);
  EXPECT_NEAR(ears(2) * k, 1.0, 1e-9);  // Pz is the strongest electrode for a source under Pz
}

}  // namespace
}  // namespace bcisim::eeg
