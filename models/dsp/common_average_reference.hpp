#pragma once
// Common average reference (Rakshit et al. 2020, Sec. III.A): at every sample, subtract the mean
// over channels from each channel, removing what is common to all electrodes.
#include <vector>

#include <Eigen/Core>

namespace bcisim::dsp {

// In place on a channels x samples block; the mean is over all channels.
void common_average_reference(Eigen::Ref<Eigen::MatrixXd> block);

// The mean is taken over `reference_channels` only (e.g. the paper's 9 electrodes out of 19) and
// subtracted from every channel of the block.
void common_average_reference(Eigen::Ref<Eigen::MatrixXd> block,
                              const std::vector<int>& reference_channels);

}  // namespace bcisim::dsp
