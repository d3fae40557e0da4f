#pragma once
// Root-locus output files read by scripts/plot.py (`plot.py root-locus CSV --out PNG`).
//
// 1) Locus CSV. First row is the header, no comment lines; one row per (gain, branch):
//      gain,branch,real,imag
//      0,0,-59.6774...,0
//    gain: K (dimensionless); branch: 0-based branch index (continuous curves, see root_locus());
//    real, imag: the closed-loop pole, 1/s. Numbers printed with %.17g (round-trip exact).
// 2) Features JSON sidecar, by convention next to the CSV as "<csv path without .csv>.features.json"
//    (root_locus_features_path()):
//      { "format": "bcisim-root-locus-features/1",
//        "open_loop_poles": [[re, im], ...], "open_loop_zeros": [[re, im], ...],
//        "margin": { "ok": true, "gain": K*, "crossing_frequency_rad_s": ω*,
//                    "poles_at_margin": [[re, im], ...], "error": "" },
//        "loop": { "lambda_per_s": λ, "delta_t_s": ΔT, "coefficients": "exact" } }   (when known:
//        what the locus is of, for the plot's title)
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "models/plant/root_locus.hpp"
#include "models/plant/transfer_function.hpp"

namespace bcisim::plant {

// The loop a locus is of (Section IV: G1(s) of eq. (17) with lambda and Delta T).
struct LoopDescription {
  double lambda_per_s = 0.0;
  double delta_t_s = 0.0;
  std::string coefficients;  // "exact" (Table I) or "rounded_eq20"
};

void write_root_locus_csv(std::ostream& out, const std::vector<RootLocusPoint>& locus);
void write_root_locus_features_json(std::ostream& out, const TransferFunction& open_loop,
                                    const StabilityMargin& margin, const std::optional<LoopDescription>& loop = std::nullopt);

// "results/locus.csv" -> "results/locus.features.json".
std::string root_locus_features_path(const std::string& csv_path);

// Writes both files; returns an error message on I/O failure, std::nullopt on success.
std::optional<std::string> write_root_locus_files(const std::string& csv_path,
                                                  const TransferFunction& open_loop,
                                                  const std::vector<RootLocusPoint>& locus,
                                                  const StabilityMargin& margin,
                                                  const std::optional<LoopDescription>& loop = std::nullopt);

}  // namespace bcisim::plant
