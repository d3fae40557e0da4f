#pragma once
// Eigen <-> JSON for saved models: {"rows": r, "cols": c, "data": [row-major values]}; vectors
// as plain arrays. nlohmann::json writes doubles as shortest round-trip decimals, so values reload
// bit-identically. Non-finite values cannot be represented in JSON and are rejected.
#include <Eigen/Dense>
#include <nlohmann/json.hpp>

namespace bcisim::ml {

nlohmann::json matrix_to_json(const Eigen::MatrixXd& m);
Eigen::MatrixXd matrix_from_json(const nlohmann::json& j);
nlohmann::json vector_to_json(const Eigen::VectorXd& v);
Eigen::VectorXd vector_from_json(const nlohmann::json& j);

}  // namespace bcisim::ml
