#pragma once
// Classifiers by name: make_classifier("svc") etc. with default parameters, and
// load_classifier(json) for any JSON written by Classifier::to_json().
#include <memory>
#include <string>
#include <vector>

#include "models/ml/classifier.hpp"

namespace bcisim::ml {

// Names: linear_svm, svc (RBF), svc_linear (SVC with the linear kernel), lda, qda, gaussian_nb,
// knn, mlp. Throws std::invalid_argument for an unknown name.
std::unique_ptr<Classifier> make_classifier(const std::string& name);
std::unique_ptr<Classifier> load_classifier(const nlohmann::json& j);
std::vector<std::string> classifier_names();

}  // namespace bcisim::ml
