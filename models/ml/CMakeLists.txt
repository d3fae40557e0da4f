# bcisim_ml: classifiers (liblinear/libsvm SVMs, logistic regression, LDA, QDA, naive Bayes, kNN, MLP, one-vs-rest
# wrapper) behind one interface with JSON save/load, the Riemannian geometry of covariance matrices
# (spd_geometry: mean, distance, tangent space), PSO feature selection (paper 1, eq. 5-8), classifier metrics and
# the statistics (Friedman eq. 21-22, one-sample and Welch t-tests, the Student t quantile of the
# control aggregates' confidence intervals), data splits.
bcisim_library(bcisim_ml
  classifier.cpp
  json_matrix.cpp
  standard_scaler.cpp
  liblinear_classifier.cpp
  spd_geometry.cpp
  svc.cpp
  lda.cpp
  qda.cpp
  gaussian_nb.cpp
  knn.cpp
  mlp.cpp
  one_vs_rest.cpp
  classifier_factory.cpp
  pso_feature_selection.cpp
  classification_metrics.cpp
  information_transfer_rate.cpp
  special_functions.cpp
  student_t.cpp
  friedman_test.cpp
  t_test.cpp
  data_split.cpp)
target_link_libraries(bcisim_ml
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json bcisim_kernel
  PRIVATE bcisim_external_libsvm bcisim_external_liblinear)
