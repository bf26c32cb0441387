#!/bin/sh
# Builds one fuzz target of tests/fuzz with clang++ (libFuzzer, ASan, UBSan) straight from the
# sources and runs it, seeded from tests/fuzz/corpus/NAME.
#   tests/fuzz/run_fuzz_target.sh NAME SECONDS [WORKDIR]
# NAME: gait_store, gait_parser, robot_controller, dataset_csv, dataset_manifest (tests/fuzz/
# CMakeLists.txt says what each fuzzes; a clang tree with GS_SANITIZE builds them as CMake
# targets instead and does not use this script). WORKDIR (default: a fresh
# temporary folder) keeps the binary, the corpus between runs, and any crash-* reproducer.
# Exit 0: no crash; 77: skipped (no clang++ or no libFuzzer); anything else: build failure or
# a crash, leak or sanitizer report (the reproducer is in WORKDIR).
set -eu

name=${1:?usage: run_fuzz_target.sh NAME SECONDS [WORKDIR]}
seconds=${2:?usage: run_fuzz_target.sh NAME SECONDS [WORKDIR]}
here=$(cd "$(dirname "$0")" && pwd)
src=$(cd "$here/../.." && pwd)
work=${3:-$(mktemp -d "${TMPDIR:-/tmp}/gs-fuzz-$name.XXXXXX")}
cxx=${CLANGXX:-clang++}

if ! command -v "$cxx" >/dev/null 2>&1; then
    echo "run_fuzz_target.sh: $cxx not found, skipping the fuzz run (install clang)"
    exit 77
fi

common="$src/core/common/*.cpp"
maxlen=65536
case "$name" in
gait_store)
    sources="$common $src/core/robot/*.cpp $src/core/gait/*.cpp $src/core/link/*.cpp"
    sources="$sources $src/core/link/transport/link_text.cpp $src/app/robotd/gait_store.cpp" ;;
gait_parser)
    sources="$common $src/core/robot/*.cpp $src/core/gait/*.cpp"
    maxlen=262144 ;;
robot_controller)
    sources="$common $src/core/robot/*.cpp $src/core/gait/*.cpp $src/core/link/*.cpp"
    sources="$sources $src/core/link/transport/link_text.cpp $src/core/link/transport/link_stats.cpp"
    for f in gait_store gait_player auth_guard robot_controller; do
        sources="$sources $src/app/robotd/$f.cpp"
    done
    maxlen=16384 ;;
dataset_csv | dataset_manifest)
    sources="$common $src/core/ident/dataset*.cpp $src/core/ident/bench_log.cpp" ;;
*)
    echo "run_fuzz_target.sh: unknown target $name"
    exit 2 ;;
esac

mkdir -p "$work/corpus"
binary="$work/fuzz_$name"
flags="-std=c++20 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined"
defs="-DGS_RESOURCE_DIR_BUILD='\"$src/resources\"' -DGS_RESOURCE_DIR_INSTALL='\"$src/resources\"'"
# Rebuilt only when a source is newer than the binary.
stale=1
if [ -x "$binary" ]; then
    stale=0
    # shellcheck disable=SC2086
    for f in "$here/fuzz_$name.cpp" $sources; do
        [ "$f" -nt "$binary" ] && stale=1 && break
    done
fi
if [ "$stale" = 1 ]; then
    # shellcheck disable=SC2086
    if ! eval "\"$cxx\" $flags $defs -w -I \"$src/core\" -I \"$src/app/robotd\" \
        -I /usr/include/eigen3 -o \"$binary\" \"$here/fuzz_$name.cpp\" $sources" \
        2>"$work/build.log"; then
        if grep -q -e "libclang_rt.fuzzer" -e "fuzzer.*not found" "$work/build.log"; then
            cat "$work/build.log"
            echo "run_fuzz_target.sh: $cxx has no libFuzzer runtime, skipping the fuzz run"
            exit 77
        fi
        cat "$work/build.log"
        echo "run_fuzz_target.sh: build failed"
        exit 1
    fi
fi

echo "run_fuzz_target.sh: fuzzing $name for $seconds s in $work"
cd "$work"
exec "$binary" -max_total_time="$seconds" -print_final_stats=1 -max_len="$maxlen" -rss_limit_mb=2048 \
    -timeout=10 corpus "$here/corpus/$name"
