# Sourced by scripts/test.sh --sanitize and scripts/fuzz.sh: the one sanitized tree both use.
# clang, ASan + UBSan with every report fatal, libFuzzer's coverage in every library, -O1 -g1
# (CMakeLists.txt: HIL_FUZZ, HIL_SANITIZE). One tree, because the suite under the sanitizers and
# the fuzz targets need the same instrumented libraries: built once, in about 6 minutes on 2 cores.
sanitized_build_dir=${HIL_SANITIZED_BUILD_DIR:-build-sanitize}
sanitized_configure() {
  if ! command -v clang++ >/dev/null; then
    echo "the sanitized build needs clang++ (scripts/setup.sh installs clang and libclang-rt-14-dev)" >&2
    return 2
  fi
  mkdir -p "$sanitized_build_dir"
  cmake -S . -B "$sanitized_build_dir" -G Ninja -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
    -DCMAKE_BUILD_TYPE=RelWithDebInfo -DHIL_FUZZ=ON -DHIL_BUILD_PERF=OFF > "$sanitized_build_dir/configure.log" 2>&1 ||
    { cat "$sanitized_build_dir/configure.log" >&2; return 2; }
}
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1
export UBSAN_OPTIONS=print_stacktrace=1
