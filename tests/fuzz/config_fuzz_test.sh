#!/usr/bin/env bash
# Fuzz.Config: builds fuzz/ with clang++ (libFuzzer + ASan + UBSan) and fuzzes the config loader
# for a bounded time over a copy of fuzz/corpus/config; fails on any crash, exits 77 (skipped)
# when clang++ or its libFuzzer runtime is missing.
# Usage: config_fuzz_test.sh SOURCE_DIR BUILD_DIR SECONDS
set -euo pipefail
source_dir=$1
build_dir=$2
seconds=$3

if ! command -v clang++ > /dev/null; then
  echo "Fuzz.Config skipped: clang++ not found (scripts/setup.sh installs clang)"
  exit 77
fi
probe=$(mktemp -d)
trap 'rm -rf "$probe"' EXIT
echo 'extern "C" int LLVMFuzzerTestOneInput(const char*, unsigned long) { return 0; }' > "$probe/p.cpp"
if ! clang++ -fsanitize=fuzzer "$probe/p.cpp" -o "$probe/p" 2> "$probe/err"; then
  echo "Fuzz.Config skipped: clang++ cannot link -fsanitize=fuzzer (libclang-rt-dev missing?)"
  cat "$probe/err"
  exit 77
fi

echo "== build $build_dir/config_fuzz"
mkdir -p "$build_dir"
cmake -S "$source_dir/fuzz" -B "$build_dir" -DCMAKE_CXX_COMPILER=clang++ > "$build_dir/configure.log" 2>&1 ||
  { cat "$build_dir/configure.log"; exit 1; }
cmake --build "$build_dir" -j2

# The run writes new inputs into its corpus: a fresh copy, never the repository's.
run_dir="$build_dir/run"
rm -rf "$run_dir"
mkdir -p "$run_dir/corpus" "$run_dir/artifacts"
cp "$source_dir"/fuzz/corpus/config/* "$run_dir/corpus/"

echo "== fuzz for $seconds s ($(ls "$run_dir/corpus" | wc -l) seed files)"
status=0
"$build_dir/config_fuzz" -max_total_time="$seconds" -timeout=5 -rss_limit_mb=2048 \
  -dict="$source_dir/fuzz/config.dict" -artifact_prefix="$run_dir/artifacts/" \
  -print_final_stats=1 "$run_dir/corpus" > "$run_dir/fuzz.log" 2>&1 || status=$?
grep -E '^#[0-9]+[[:space:]]+(INITED|DONE)' "$run_dir/fuzz.log" || true
grep '^stat::' "$run_dir/fuzz.log" || true
if ((status != 0)) || [ -n "$(ls -A "$run_dir/artifacts")" ]; then
  tail -60 "$run_dir/fuzz.log"
  echo "Fuzz.Config FAILED (exit $status); inputs that broke the loader:"
  ls -l "$run_dir/artifacts"
  exit 1
fi
echo "Fuzz.Config passed; new inputs found: $run_dir/corpus (see fuzz/README.md to merge them)"
