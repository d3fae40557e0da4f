// results/baselines/ updates: what is written, CHANGES.md, and that an update which cannot
// complete (or was killed) leaves the old tree whole.
#include <gtest/gtest.h>

#include <map>

#include "engine/run/regression/baseline_store.hpp"
#include "engine/run/regression/comparison.hpp"
#include "tests/run/regression/regression_test_support.hpp"

using namespace bcisim::run::regression;
using bcisim::regression_test::scratch;
using bcisim::regression_test::slurp;
using bcisim::regression_test::write;
namespace fs = std::filesystem;

namespace {

std::map<std::string, std::string> tree(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) files[e.path().lexically_relative(dir).generic_string()] = slurp(e.path());
  return files;
}

fs::path make_run(const fs::path& dir, const std::string& tag) {
  write(dir / "metrics.json", "{\"tag\": \"" + tag + "\"}\n");
  write(dir / "trials.csv", "a\n" + tag + "\n");
  write(dir / "events.jsonl", tag + "\n");
  return dir;
}

}  // namespace

TEST(BaselineStore, AnUpdateWritesEachScenarioAndOneChangesLine) {
  const fs::path root = scratch("store_update");
  const fs::path baselines = root / "baselines";
  write(baselines / "tolerances.yaml", "tolerances: []\n");
  update_baselines(baselines, {{"a", make_run(root / "run_a", "1")}, {"b", make_run(root / "run_b", "2")}}, {}, "- first");
  EXPECT_EQ(slurp(baselines / "a" / "metrics.json"), "{\"tag\": \"1\"}\n");
  EXPECT_EQ(slurp(baselines / "b" / "trials.csv"), "a\n2\n");
  EXPECT_EQ(slurp(baselines / "a" / "files.sha256"), format_digests(digest_run_files(root / "run_a")));
  EXPECT_EQ(slurp(baselines / "tolerances.yaml"), "tolerances: []\n");  // kept
  update_baselines(baselines, {{"a", make_run(root / "run_a2", "3")}}, {"b"}, "- second");
  EXPECT_EQ(slurp(baselines / "a" / "metrics.json"), "{\"tag\": \"3\"}\n");
  EXPECT_FALSE(fs::exists(baselines / "b"));  // retired
  const std::string changes = slurp(baselines / "CHANGES.md");
  EXPECT_NE(changes.find("# Baseline changes"), std::string::npos);
  EXPECT_NE(changes.find("- first\n- second\n"), std::string::npos) << changes;
  EXPECT_FALSE(fs::exists(root / "baselines.partial"));
  EXPECT_EQ(baseline_names(baselines), std::vector<std::string>{"a"});
}

TEST(BaselineStore, AnUpdateThatCannotCompleteLeavesTheOldTreeWhole) {
  const fs::path root = scratch("store_failed");
  const fs::path baselines = root / "baselines";
  update_baselines(baselines, {{"a", make_run(root / "run_a", "1")}}, {}, "- first");
  const auto before = tree(baselines);
  const fs::path broken = make_run(root / "run_broken", "2");
  fs::remove(broken / "trials.csv");  // the second scenario's run is incomplete
  EXPECT_THROW(update_baselines(baselines, {{"a", make_run(root / "run_a2", "3")}, {"b", broken}}, {}, "- second"), std::runtime_error);
  EXPECT_EQ(tree(baselines), before);
  EXPECT_FALSE(fs::exists(root / "baselines.partial"));
}

TEST(BaselineStore, LeftoversOfAKilledUpdateAreCleanedUp) {
  const fs::path root = scratch("store_recover");
  const fs::path baselines = root / "baselines";
  update_baselines(baselines, {{"a", make_run(root / "run_a", "1")}}, {}, "- first");
  const auto before = tree(baselines);
  // Killed while staging: a partial copy beside the tree.
  write(root / "baselines.partial" / "a" / "metrics.json", "{\"half\": tr");
  EXPECT_NE(recover_interrupted_update(baselines).find("removed"), std::string::npos);
  EXPECT_FALSE(fs::exists(root / "baselines.partial"));
  EXPECT_EQ(tree(baselines), before);
  // Killed between the two renames of the fallback: the old tree is put back.
  fs::rename(baselines, root / "baselines.old");
  EXPECT_NE(recover_interrupted_update(baselines).find("restored"), std::string::npos);
  EXPECT_EQ(tree(baselines), before);
  EXPECT_EQ(recover_interrupted_update(baselines), "");
}
