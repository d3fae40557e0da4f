#include "tests/scenario/test_support.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "engine/scenario/scenario_error.hpp"

namespace bcisim::scenario::testing {

ScratchDir::ScratchDir() {
  const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
  path_ = std::filesystem::path(BCISIM_BINARY_DIR) / "tests" / "scenario_scratch" /
          (std::string(info->test_suite_name()) + "." + info->name());
  std::filesystem::remove_all(path_);
  std::filesystem::create_directories(path_);
}

std::filesystem::path ScratchDir::write(const std::string& name, std::string_view text) const {
  const std::filesystem::path file = path_ / name;
  std::filesystem::create_directories(file.parent_path());
  std::ofstream stream(file, std::ios::binary);
  stream << text;
  return file;
}

std::filesystem::path data_dir() {
  return std::filesystem::path(BCISIM_SOURCE_DIR) / "tests" / "scenario" / "data";
}

std::string error_of(const std::function<void()>& action) {
  try {
    action();
  } catch (const ScenarioError& error) {
    return error.what();
  } catch (const std::exception& error) {
    return std::string("other exception: ") + error.what();
  }
  return "no error";
}

}  // namespace bcisim::scenario::testing
