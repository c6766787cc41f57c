// Test helpers: a scratch folder of its own for each test, so tests run in parallel (ctest -j) never share files.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace ff::testing_support {

/// A fresh, empty folder under the system temp folder, named after the running test and the process.
inline std::filesystem::path scratch_dir(const std::string& tag) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string test = info ? std::string(info->test_suite_name()) + "." + info->name() : "no_test";
  const auto dir = std::filesystem::temp_directory_path() /
                   ("featherfold-" + tag + "-" + test + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

/// scratch_dir(tag) for the lifetime of the object: removed with everything in it at the end of the test.
struct ScratchFolder {
  std::filesystem::path dir;
  explicit ScratchFolder(const std::string& tag) : dir(scratch_dir(tag)) {}
  ScratchFolder(const ScratchFolder&) = delete;
  ScratchFolder& operator=(const ScratchFolder&) = delete;
  ~ScratchFolder() {
    std::error_code ignored;
    std::filesystem::remove_all(dir, ignored);
  }
  /// Writes `text` to `file` in the folder and returns the file's path.
  std::string write(const std::string& file, const std::string& text) const {
    std::ofstream(dir / file) << text;
    return (dir / file).string();
  }
};

}  // namespace ff::testing_support
