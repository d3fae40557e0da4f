#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "engine/run/output_directory.hpp"

namespace fs = std::filesystem;
using bcisim::run::OutputDirectory;

namespace {
fs::path scratch(const std::string& name) {
  const fs::path p = fs::path(BCISIM_BINARY_DIR) / "test-scratch" / "output_directory" / name;
  fs::remove_all(p);
  fs::remove_all(fs::path(p.string() + ".partial"));
  fs::create_directories(p.parent_path());
  return p;
}
std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}
}  // namespace

TEST(OutputDirectory, NothingAppearsUntilCommit) {
  const fs::path dir = scratch("commit");
  {
    OutputDirectory out(dir);
    out.write_file("a.txt", "alpha");
    EXPECT_FALSE(fs::exists(dir));
    EXPECT_TRUE(fs::exists(fs::path(dir.string() + ".partial") / "a.txt"));
    out.commit();
  }
  EXPECT_EQ(slurp(dir / "a.txt"), "alpha");
  EXPECT_FALSE(fs::exists(fs::path(dir.string() + ".partial")));
}

TEST(OutputDirectory, AbandonedRunLeavesNothing) {
  const fs::path dir = scratch("abandon");
  {
    OutputDirectory out(dir);
    out.write_file("metrics.json", "{}");
    // no commit: as if the run threw
  }
  EXPECT_FALSE(fs::exists(dir));
  EXPECT_FALSE(fs::exists(fs::path(dir.string() + ".partial")));
}

TEST(OutputDirectory, CommitReplacesAnEarlierRun) {
  const fs::path dir = scratch("replace");
  {
    OutputDirectory out(dir);
    out.write_file("old.txt", "old");
    out.commit();
  }
  {
    OutputDirectory out(dir);
    out.write_file("new.txt", "new");
    // The earlier run stays complete and untouched until the new one commits.
    EXPECT_TRUE(fs::exists(dir / "old.txt"));
    out.commit();
  }
  EXPECT_FALSE(fs::exists(dir / "old.txt"));
  EXPECT_EQ(slurp(dir / "new.txt"), "new");
}

TEST(OutputDirectory, TrailingSlashIsAccepted) {
  const fs::path dir = scratch("slash");
  OutputDirectory out(dir.string() + "/");
  out.write_file("x", "y");
  out.commit();
  EXPECT_TRUE(fs::exists(dir / "x"));
}
