#pragma once
// A test process's scratch folder, <tmp>/hil_<suite>_<pid>: removed when the process ends with
// every test passed, kept (and named on stderr) when one failed, so that its files can be read.
// Each ctest case is a process of its own (gtest_discover_tests), so folders neither collide nor
// pile up: before this, each suite run left about 2 GB of run outputs in /tmp, and a CI machine's
// disk filled mid-suite.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <map>
#include <string>
#include <system_error>

namespace hil::test_support {

class ScratchDirs {
 public:
  static ScratchDirs& instance() {
    static ScratchDirs dirs;  // built after gtest's UnitTest (a test calls this), so destroyed before it
    return dirs;
  }
  std::filesystem::path root(const std::string& suite) {
    auto [it, fresh] = roots_.try_emplace(suite);
    if (fresh) it->second = std::filesystem::temp_directory_path() / ("hil_" + suite + "_" + std::to_string(::getpid()));
    return it->second;
  }
  ScratchDirs(const ScratchDirs&) = delete;
  ScratchDirs& operator=(const ScratchDirs&) = delete;

 private:
  ScratchDirs() = default;
  ~ScratchDirs() {
    const bool passed = ::testing::UnitTest::GetInstance()->Passed();
    for (const auto& [suite, dir] : roots_) {
      std::error_code ec;  // a folder that cannot be removed is left, never an exception at exit
      if (passed) std::filesystem::remove_all(dir, ec);
      else if (std::filesystem::exists(dir, ec)) std::fprintf(stderr, "a test failed: its files are kept in %s\n", dir.c_str());
    }
  }
  std::map<std::string, std::filesystem::path> roots_;
};

// An empty folder <scratch root>/<name>, created.
inline std::filesystem::path scratchDir(const std::string& suite, const std::string& name) {
  const auto d = ScratchDirs::instance().root(suite) / name;
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

}  // namespace hil::test_support
