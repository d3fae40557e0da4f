#include "models/dsp/common_average_reference.hpp"

#include <stdexcept>

namespace bcisim::dsp {

void common_average_reference(Eigen::Ref<Eigen::MatrixXd> block) {
  if (block.rows() == 0) return;
  const Eigen::RowVectorXd mean = block.colwise().mean();
  block.rowwise() -= mean;
}

void common_average_reference(Eigen::Ref<Eigen::MatrixXd> block,
                              const std::vector<int>& reference_channels) {
  if (reference_channels.empty()) throw std::invalid_argument("CAR: empty reference set");
  Eigen::RowVectorXd mean = Eigen::RowVectorXd::Zero(block.cols());
  for (const int c : reference_channels) {
    if (c < 0 || c >= block.rows()) throw std::out_of_range("CAR: reference channel index");
    mean += block.row(c);
  }
  mean /= static_cast<double>(reference_channels.size());
  block.rowwise() -= mean;
}

}  // namespace bcisim::dsp
