#!/bin/sh
# Builds the link decoder fuzz target with clang++ (libFuzzer, ASan, UBSan) straight from
# the sources and runs it.
#   tests/link/run_fuzz.sh SECONDS [WORKDIR]
# WORKDIR (default: a fresh temporary folder) keeps the binary, the corpus between runs, and
# any crash-* reproducer. Exit 0: no crash; 77: skipped (no clang++ or no libFuzzer);
# anything else: build failure or a crash (the reproducer is in WORKDIR).
set -eu

seconds=${1:?usage: run_fuzz.sh SECONDS [WORKDIR]}
here=$(cd "$(dirname "$0")" && pwd)
src=$(cd "$here/../.." && pwd)
work=${2:-$(mktemp -d "${TMPDIR:-/tmp}/gs-fuzz-link.XXXXXX")}
cxx=${CLANGXX:-clang++}

if ! command -v "$cxx" >/dev/null 2>&1; then
    echo "run_fuzz.sh: $cxx not found, skipping the fuzz run (install clang)"
    exit 77
fi

mkdir -p "$work/corpus"
flags="-std=c++20 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined"
# shellcheck disable=SC2086
if ! "$cxx" $flags -Wall -Wextra -I "$src/core" -o "$work/fuzz_link_decoder" \
    "$here/fuzz_link_decoder.cpp" "$src"/core/link/*.cpp 2>"$work/build.log"; then
    if grep -q -e "libclang_rt.fuzzer" -e "fuzzer.*not found" "$work/build.log"; then
        cat "$work/build.log"
        echo "run_fuzz.sh: $cxx has no libFuzzer runtime, skipping the fuzz run"
        exit 77
    fi
    cat "$work/build.log"
    echo "run_fuzz.sh: build failed"
    exit 1
fi
cat "$work/build.log"

echo "run_fuzz.sh: fuzzing for $seconds s in $work"
cd "$work"
exec ./fuzz_link_decoder -max_total_time="$seconds" -print_final_stats=1 corpus
