#include "models/ml/classifier_factory.hpp"

#include <stdexcept>

#include "models/ml/gaussian_nb.hpp"
#include "models/ml/knn.hpp"
#include "models/ml/lda.hpp"
#include "models/ml/linear_svm.hpp"
#include "models/ml/logistic_regression.hpp"
#include "models/ml/mlp.hpp"
#include "models/ml/one_vs_rest.hpp"
#include "models/ml/qda.hpp"
#include "models/ml/svc.hpp"

namespace bcisim::ml {

std::vector<std::string> classifier_names() {
  return {"linear_svm", "logistic_regression", "svc", "svc_linear", "svc_sigmoid", "lda", "lda_shrinkage", "qda", "gaussian_nb", "knn", "mlp"};
}

std::unique_ptr<Classifier> make_classifier(const std::string& name) {
  if (name == LinearSvm::kName) return std::make_unique<LinearSvm>();
  if (name == LogisticRegression::kName) return std::make_unique<LogisticRegression>();
  if (name == Svc::kName) return std::make_unique<Svc>();
  if (name == "svc_linear") return std::make_unique<Svc>(SvcParams{.kernel = SvcKernel::kLinear});
  // Paper 3's MSVM (svc.hpp): the sigmoid ("MLP") kernel with sklearn's defaults.
  if (name == "svc_sigmoid") return std::make_unique<Svc>(SvcParams{.kernel = SvcKernel::kSigmoid});
  if (name == Lda::kName) return std::make_unique<Lda>();
  // sklearn LinearDiscriminantAnalysis(solver='lsqr', shrinkage='auto'): the usual ERP classifier
  // (Blankertz et al. 2011), robust with more features than a calibration has epochs per class.
  if (name == "lda_shrinkage") return std::make_unique<Lda>(LdaParams{.solver = LdaSolver::kLsqr, .shrinkage = LdaShrinkage::kLedoitWolf});
  if (name == Qda::kName) return std::make_unique<Qda>();
  if (name == GaussianNb::kName) return std::make_unique<GaussianNb>();
  if (name == Knn::kName) return std::make_unique<Knn>();
  if (name == Mlp::kName) return std::make_unique<Mlp>();
  const std::string ovr_prefix = OneVsRest::kNamePrefix;
  if (name.compare(0, ovr_prefix.size(), ovr_prefix) == 0) {
    return std::make_unique<OneVsRest>(name.substr(ovr_prefix.size()));
  }
  std::string known;
  for (const auto& n : classifier_names()) known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown classifier '" + name + "' (" + known + ")");
}

std::unique_ptr<Classifier> load_classifier(const nlohmann::json& j) {
  // "svc_linear", "svc_sigmoid" and "lda_shrinkage" are only factory aliases: the JSON of any Svc
  // says "svc" and keeps its kernel, that of any Lda says "lda" and keeps its solver and
  // shrinkage; a OneVsRest says "ovr:<base name()>" and keeps the base params.
  auto c = make_classifier(j.at("name").get<std::string>());
  c->load_json(j);
  return c;
}

}  // namespace bcisim::ml
