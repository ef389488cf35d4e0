// The replay program of a fuzz target in the normal build: runs the target's seeds, then every
// file named on the command line or found in a folder named there (the regression inputs, and
// a fuzzing run's corpus when a developer passes it). `--regressions DIR` names a folder that
// may not exist yet (a target whose fuzzing has found nothing has none). A crash or a failed
// requirement aborts; a run that had no input at all fails, so the ctest cannot pass vacuously.
#include <cstdio>
#include <filesystem>
#include <string>
#include <string_view>

#include "tests/fuzz/fuzz_target.hpp"

namespace {

void runOne(const std::string& input) {
  LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(input.data()), input.size());
}

}  // namespace

int main(int argc, char** argv) {
  int seeds = 0, files = 0;
  for (const std::string& seed : hil::fuzz::seeds()) {
    runOne(seed);
    ++seeds;
  }
  for (int i = 1; i < argc; ++i) {
    const bool optional = std::string_view(argv[i]) == "--regressions" && i + 1 < argc;
    const std::filesystem::path p(argv[optional ? ++i : i]);
    if (optional && !std::filesystem::exists(p)) {
      std::printf("no regression inputs yet (%s)\n", p.c_str());
      continue;
    }
    if (std::filesystem::is_directory(p)) {
      for (const std::string& f : hil::fuzz::filesIn(p.string(), "")) {
        runOne(hil::fuzz::readFile(f));
        ++files;
      }
    } else {
      runOne(hil::fuzz::readFile(p.string()));
      ++files;
    }
  }
  std::printf("%s: %d seeds and %d files ran without a finding\n", argv[0], seeds, files);
  return seeds + files > 0 ? 0 : 1;
}
