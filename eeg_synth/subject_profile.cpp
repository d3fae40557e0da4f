#include "eeg_synth/subject_profile.hpp"

#include <algorithm>
#include <stdexcept>

#include "engine/kernel/random.hpp"

namespace bcisim::eeg {
namespace {

double draw_truncated(kernel::RandomStream& rng, const ParamDistribution& d) {
  if (d.lo > d.hi) throw std::invalid_argument("population parameter with lo > hi");
  if (!(d.sd > 0.0)) return std::clamp(d.mean, d.lo, d.hi);
  for (int i = 0; i < 64; ++i) {
    const double x = rng.normal(d.mean, d.sd);
    if (x >= d.lo && x <= d.hi) return x;
  }
  return std::clamp(d.mean, d.lo, d.hi);
}

}  // namespace

SubjectProfile draw_subject(const PopulationParams& population, std::uint64_t population_seed,
                            std::uint64_t subject_index) {
  kernel::RandomStream rng({population_seed, subject_index, kernel::StreamKey::kNone, "eeg/population"});
  SubjectProfile p;
  p.population_seed = population_seed;
  p.subject_index = subject_index;
#define BCISIM_EEG_DRAW(name, unit, mean, sd, lo, hi, doc) p.name = draw_truncated(rng, population.name);
  BCISIM_EEG_SUBJECT_FIELDS(BCISIM_EEG_DRAW)
#undef BCISIM_EEG_DRAW
  const double u = p.bci_inefficiency;
  p.erd_mu_depth *= 1.0 - u;
  p.erd_beta_depth *= 1.0 - u;
  p.ers_beta_magnitude *= 1.0 - u;
  p.ssvep_amplitude_uv *= 1.0 - 0.5 * u;
  p.p300_amplitude_uv *= 1.0 - 0.5 * u;
  return p;
}

std::vector<SubjectProfile> default_subjects(std::size_t count, std::uint64_t population_seed) {
  const PopulationParams population;
  std::vector<SubjectProfile> out;
  out.reserve(count);
  for (std::size_t i = 0; i < count; ++i) out.push_back(draw_subject(population, population_seed, i));
  return out;
}

std::vector<ProfileRow> describe(const SubjectProfile& profile) {
  std::vector<ProfileRow> rows;
  rows.push_back({"population_seed", static_cast<double>(profile.population_seed), "", "seed of the population draw"});
  rows.push_back({"subject_index", static_cast<double>(profile.subject_index), "", "index of the subject in the population"});
#define BCISIM_EEG_ROW(name, unit, mean, sd, lo, hi, doc) rows.push_back({#name, profile.name, unit, doc});
  BCISIM_EEG_SUBJECT_FIELDS(BCISIM_EEG_ROW)
#undef BCISIM_EEG_ROW
  return rows;
}

std::vector<PopulationRow> describe(const PopulationParams& population) {
  std::vector<PopulationRow> rows;
#define BCISIM_EEG_POP_ROW(name, unit, mean, sd, lo, hi, doc) rows.push_back({#name, population.name, unit, doc});
  BCISIM_EEG_SUBJECT_FIELDS(BCISIM_EEG_POP_ROW)
#undef BCISIM_EEG_POP_ROW
  return rows;
}

}  // namespace bcisim::eeg
