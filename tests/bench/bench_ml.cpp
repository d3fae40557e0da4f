// Classifier prediction cost (one sample, d = 20 features, trained on 300 samples, two classes)
// and PSO feature selection (paper 1, eq. 5-8) at the SSVEP decoder's size: 198 features x 300
// samples, 30 particles x 100 iterations. Link: bcisim_ml + benchmark::benchmark_main.
#include <benchmark/benchmark.h>

#include <memory>
#include <string>

#include "engine/kernel/random.hpp"
#include "models/ml/classifier_factory.hpp"
#include "models/ml/pso_feature_selection.hpp"

namespace {

using namespace bcisim::ml;
using bcisim::kernel::RandomStream;

constexpr int kSamples = 300;
constexpr int kFeatures = 20;

struct Data {
  Eigen::MatrixXd x;
  Labels y;
};

Data make_data(int n, int d, int informative, std::uint64_t seed) {
  RandomStream rng = RandomStream::from_seed(seed);
  Data out{Eigen::MatrixXd(n, d), Labels(static_cast<std::size_t>(n))};
  for (int i = 0; i < n; ++i) {
    const int c = i % 2;
    out.y[static_cast<std::size_t>(i)] = c;
    for (int f = 0; f < d; ++f) {
      out.x(i, f) = rng.normal() + (f < informative ? (c ? 0.7 : -0.7) : 0.0);
    }
  }
  return out;
}

void BM_Predict(benchmark::State& state, const std::string& name) {
  const Data train = make_data(kSamples, kFeatures, 5, 1);
  const Data test = make_data(64, kFeatures, 5, 2);
  auto clf = make_classifier(name);
  clf->fit(train.x, train.y);
  Eigen::Index row = 0;
  for (auto _ : state) {
    const Eigen::MatrixXd sample = test.x.row(row);
    benchmark::DoNotOptimize(clf->predict(sample));
    row = (row + 1) % test.x.rows();
  }
  state.SetLabel(name);
}

void BM_Fit(benchmark::State& state, const std::string& name) {
  const Data train = make_data(kSamples, kFeatures, 5, 1);
  for (auto _ : state) {
    auto clf = make_classifier(name);
    clf->fit(train.x, train.y);
    benchmark::DoNotOptimize(clf.get());
  }
  state.SetLabel(name);
}

void BM_PsoDistanceSums198x300(benchmark::State& state) {
  const Data data = make_data(kSamples, 198, 12, 3);
  for (auto _ : state) benchmark::DoNotOptimize(feature_distance_sums(data.x, data.y));
}
BENCHMARK(BM_PsoDistanceSums198x300)->Unit(benchmark::kMillisecond);

// The whole selection as a decoder calibrates it: distance sums + 30 x 100 swarm, k = 20.
void BM_PsoSelect198x300(benchmark::State& state) {
  const Data data = make_data(kSamples, 198, 12, 3);
  for (auto _ : state) {
    RandomStream rng = RandomStream::from_seed(7);
    benchmark::DoNotOptimize(
        pso_select_features(data.x, data.y, PsoParams{}.fixed_count(20), rng));
  }
}
BENCHMARK(BM_PsoSelect198x300)->Unit(benchmark::kMillisecond);

void BM_ExactOptimum198(benchmark::State& state) {
  const Data data = make_data(kSamples, 198, 12, 3);
  const FeatureDistanceSums sums = feature_distance_sums(data.x, data.y);
  for (auto _ : state) benchmark::DoNotOptimize(exact_fixed_count_optimum(sums, 20, 20, 1e-6));
}
BENCHMARK(BM_ExactOptimum198)->Unit(benchmark::kMicrosecond);

const bool kRegistered = [] {
  for (const std::string& name : classifier_names()) {
    benchmark::RegisterBenchmark(("BM_Predict/" + name).c_str(), BM_Predict, name)
        ->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(("BM_Fit/" + name).c_str(), BM_Fit, name)
        ->Unit(benchmark::kMillisecond);
  }
  return true;
}();

}  // namespace
