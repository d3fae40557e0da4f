#pragma once
// The experiments of Rakshit, Konar, Nagar 2020 (paper 1): plant_step (the Table I motor and the
// Section IV analysis), synth (the Section V.B calibration session as EEG), decoders (the
// offline evaluation of Section V.E-VI) and closed_loop (Tables IX-X). This folder holds paper
// 1's whole loop; engine/run/decoding holds what its decoders share with other systems.
#include "engine/run/run_scenario.hpp"

namespace bcisim::run {

void add_rakshit2020_experiments(ExperimentRegistry& registry);
// A registry with paper 1's experiments only (in-process tests, benchmarks).
ExperimentRegistry rakshit2020_experiments();

}  // namespace bcisim::run
