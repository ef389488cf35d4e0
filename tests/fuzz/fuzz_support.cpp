// The helpers of fuzz_target.hpp, and the HIL_FUZZ_SEEDS_OUT hook of the libFuzzer build.
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/fuzz/fuzz_target.hpp"

namespace hil::fuzz {

void require(bool ok, const char* what) {
  if (ok) return;
  std::fprintf(stderr, "fuzz target: requirement failed: %s\n", what);
  std::abort();
}

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    std::fprintf(stderr, "fuzz target: cannot read %s\n", path.c_str());
    std::abort();
  }
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> filesIn(const std::string& dir, std::string_view suffix) {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    const std::string p = e.path().string();
    if (e.is_regular_file() && p.ends_with(suffix)) out.push_back(p);
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::string scratchFile(std::string_view suffix) {
  // Removed at exit (libFuzzer and the replay main both return or call exit); a crash keeps it.
  struct Scratch {
    std::vector<std::string> paths;
    ~Scratch() {
      for (const std::string& p : paths) std::remove(p.c_str());
    }
  };
  static Scratch scratch;
  const auto dir = std::filesystem::temp_directory_path();
  scratch.paths.push_back((dir / ("hil-fuzz-" + std::to_string(::getpid()) + std::string(suffix))).string());
  return scratch.paths.back();
}

}  // namespace hil::fuzz

#ifdef HIL_LIBFUZZER
// libFuzzer calls this once before fuzzing: scripts/fuzz.sh asks here for the target's seeds.
extern "C" int LLVMFuzzerInitialize(int*, char***) {
  const char* out = std::getenv("HIL_FUZZ_SEEDS_OUT");
  if (out == nullptr) return 0;
  std::filesystem::create_directories(out);
  int n = 0;
  for (const std::string& seed : hil::fuzz::seeds()) {
    std::ofstream f(std::filesystem::path(out) / ("seed-" + std::to_string(n++)), std::ios::binary);
    f.write(seed.data(), static_cast<std::streamsize>(seed.size()));
  }
  std::printf("wrote %d seeds to %s\n", n, out);
  std::exit(0);
}
#endif
