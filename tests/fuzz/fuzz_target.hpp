#pragma once
// What every fuzz target in tests/fuzz provides and may use. A target is one source file that
// defines LLVMFuzzerTestOneInput (libFuzzer's entry point) and hil::fuzz::seeds(): its first
// inputs, built from the project's own files and codecs so that the fuzzer starts from what the
// bench really reads. The same file links two ways:
//   - with fuzz_main.cpp into a replay program of the normal build, which runs the seeds and
//     every file it is given (tests/fuzz/regressions/TARGET/: each crash the fuzzer ever found)
//     — a ctest of the ordinary suite;
//   - with -fsanitize=fuzzer under clang (-DHIL_FUZZ=ON, scripts/fuzz.sh), where libFuzzer
//     drives it; HIL_FUZZ_SEEDS_OUT=DIR then writes the seeds there and exits.
// A target fails with require(): a message on stderr and abort(), which both a sanitizer and
// ctest see. Errors a parser is documented to throw for bad input (ConfigError, DbcError) are
// the expected answer to most fuzz inputs and are caught by the target; any other exception
// escapes and is a finding.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace hil::fuzz {

std::vector<std::string> seeds();

// Aborts with `what` when `ok` is false (assert() is compiled out of RelWithDebInfo).
void require(bool ok, const char* what);

// The file's bytes; aborts when it cannot be read (a seed that is missing is a broken target).
std::string readFile(const std::string& path);
// Every regular file in `dir` whose name ends in `suffix`, sorted by name.
std::vector<std::string> filesIn(const std::string& dir, std::string_view suffix);

// A path this process may write a fuzz input to, for readers that take a file (candump logs).
std::string scratchFile(std::string_view suffix);

}  // namespace hil::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);
