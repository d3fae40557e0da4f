#pragma once
// Classifiers by name: make_classifier("svc") etc. with default parameters, and
// load_classifier(json) for any JSON written by Classifier::to_json().
#include <memory>
#include <string>
#include <vector>

#include "models/ml/classifier.hpp"

namespace bcisim::ml {

// Names: linear_svm, logistic_regression (liblinear, as sklearn's solver='liblinear'), svc (RBF), svc_linear (SVC with the linear kernel), svc_sigmoid (SVC with
// the sigmoid kernel, sklearn's defaults gamma 'scale', coef0 0; MATLAB's 'mlp' defaults are
// kMatlabMlpKernelParams, svc.hpp), lda, lda_shrinkage, qda, gaussian_nb, knn, mlp; and
// "ovr:<name>" for any of them: a OneVsRest (one_vs_rest.hpp) of that base with its defaults (for
// other base parameters construct OneVsRest(name, params)). Throws std::invalid_argument for an
// unknown name. classifier_names() lists the plain names (the "ovr:" ones are derived).
std::unique_ptr<Classifier> make_classifier(const std::string& name);
std::unique_ptr<Classifier> load_classifier(const nlohmann::json& j);
std::vector<std::string> classifier_names();

}  // namespace bcisim::ml
