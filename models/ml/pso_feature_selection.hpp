#pragma once
// Feature selection by particle swarm optimisation of Obj3 = Obj1 / (delta + Obj2) (paper 1,
// Section III.B.3, eq. 5-8).
//
// Reading of eq. (5)-(7). f_{i,j,k} is feature i of sample k of class G_j. The norm
// ||f_{i,j,k}, f_{i,j,l}|| is the distance between two SCALARS, |f_{i,j,k} - f_{i,j,l}|, and the
// sum over i runs over the selected features only. Hence, per feature i,
//   A_i = sum_j sum_{k<l in G_j} |f_{i,k} - f_{i,l}|        (intra-class, eq. 5)
//   B_i = sum_{j<j'} sum_{k in G_j, l in G_j'} |f_{i,k} - f_{i,l}|   (inter-class, eq. 6-7)
// and for a selection S: Obj1 = sum_{i in S} A_i, Obj2 = sum_{i in S} B_i. Counting ordered
// instead of unordered pairs scales both sums by 2 and leaves the minimiser unchanged. A_i and B_i
// are precomputed once in O(n log n) per feature (sorted prefix sums), so each objective
// evaluation costs O(d) instead of O(n^2 d).
//
// The trivial optimum. A ratio of sums is never below the smallest single ratio (the mediant
// inequality: sum A / sum B >= min_i A_i / B_i), so the unconstrained minimum of eq. (8) is the
// single best feature. More generally the optimum over |S| in [m, M] always has exactly m
// features: removing the worst-ratio feature of any S never increases the ratio. The paper gives
// no guard. Ours: a cardinality range [min_features, max_features] enforced by REPAIR (a
// particle with too few features gains the unselected ones of highest priority, one with too many
// loses the selected ones of lowest priority; priority = velocity for kSigmoid, position for
// kThreshold; ties: lower index first). By the argument above a range is equivalent to the FIXED
// COUNT k = min_features, and the swarm searches a fixed count far better (5 informative of 50
// features, 200 samples, 10 seeds: all 10 reach the exact optimum with k = 5, none with a range
// [4, 10] or the unguarded [1, 50], which end about 30-50 % above it), so set
// min_features = max_features = k (fixed_count(k)) and choose k by validating the downstream
// classifier. The defaults (1, all) are the paper's
// objective as stated. exact_fixed_count_optimum() solves the constrained problem exactly
// (Dinkelbach's method); the swarm is kept because the paper specifies it.
//
// Encodings. kSigmoid (default; binary PSO, Kennedy and Eberhart 1997): per bit
// v <- w v + c1 r1 (p - x) + c2 r2 (g - x) on the bits, r1, r2 ~ U[0,1), v clamped to
// [-v_max, v_max], bit = 1 if u < sigmoid(v). kThreshold: the same update on a continuous
// position in [0, 1]^d (clamped), bit = position > 0.5; it is kept for comparison and does worse
// here: with w = 0.729 and c1 + c2 = 4 > 2 (1 + w) the continuous swarm is outside the
// first-order stability region and oscillates against the clamps. Inertia 0.729 and
// c1 = c2 = 2.0 as the paper states (Section III.B.3); REFERENCE.md notes Clerc's constriction
// (0.7298, 1.4962) as an alternative. Initial bits Bernoulli(0.5) (positions U[0,1)), velocities
// U(-v_max, v_max). All draws come from the RandomStream passed in, in a fixed order.
#include <vector>

#include <Eigen/Dense>
#include <nlohmann/json.hpp>

#include "engine/kernel/random.hpp"
#include "models/ml/classifier.hpp"

namespace bcisim::ml {

// How a particle's state becomes a feature subset (see the header comment).
enum class PsoEncoding { kThreshold, kSigmoid };

struct PsoParams {
  PsoEncoding encoding = PsoEncoding::kSigmoid;
  int particles = 30;
  int iterations = 100;
  double inertia = 0.729;
  double c1 = 2.0;  // self-confidence
  double c2 = 2.0;  // swarm confidence
  double v_max = 0.0;  // 0: the encoding's default, 1 (kThreshold) or 4 (kSigmoid)
  double delta = 1e-6;
  int min_features = 1;
  int max_features = 0;  // 0 means all features

  // The recommended guard: exactly k features.
  PsoParams& fixed_count(int k) {
    min_features = k;
    max_features = k;
    return *this;
  }
};

// PSO parameters as JSON (saved with the models of the decoders that use PSO), and back.
nlohmann::json to_json(const PsoParams& params);
PsoParams pso_params_from_json(const nlohmann::json& j);

// Per-feature pair-distance sums of eq. (5) and (6).
struct FeatureDistanceSums {
  Eigen::VectorXd intra;  // A_i
  Eigen::VectorXd inter;  // B_i
};
FeatureDistanceSums feature_distance_sums(const Eigen::MatrixXd& x, const Labels& y);

// Obj3 of eq. (8) for a selection mask (size d); +infinity for an empty selection.
double pso_objective(const FeatureDistanceSums& sums, const std::vector<bool>& mask,
                     double delta);

struct PsoResult {
  std::vector<int> selected;         // ascending feature indices
  double objective = 0.0;            // Obj3 of the selection
  std::vector<double> best_history;  // global best after initialisation and each iteration
  long evaluations = 0;
};

PsoResult pso_select_features(const Eigen::MatrixXd& x, const Labels& y, const PsoParams& params,
                              kernel::RandomStream& rng);
PsoResult pso_select_features(const FeatureDistanceSums& sums, const PsoParams& params,
                              kernel::RandomStream& rng);

// The exact minimum of Obj3 over selections with min_features <= |S| <= max_features, by
// Dinkelbach's parametric method (each step solves min sum_{i in S} (A_i - lambda B_i) exactly
// by sorting). best_history is empty.
PsoResult exact_fixed_count_optimum(const FeatureDistanceSums& sums, int min_features,
                                    int max_features, double delta);

}  // namespace bcisim::ml
