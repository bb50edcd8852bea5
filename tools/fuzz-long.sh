#!/usr/bin/env bash
# The long fuzz campaign (docs/fuzzing.md): builds the fuzz targets of the asan preset and runs
# each for N executions or a time limit, whichever comes first, then prints per target the
# executions, executions per second, coverage (cov: edges, ft: features) and any crash. A crash
# input (crash-*, leak-*, timeout-*, oom-*) is copied into tests/fuzz/corpus/<target>/ so that the
# target's ctest replays it from then on; fix the bug and add a regression test (docs/fuzzing.md).
#
#   tools/fuzz-long.sh [-n RUNS] [-t SECONDS] [-b DIR] [TARGET...]
#
#   -n RUNS     executions per target (default 10000000)
#   -t SECONDS  time limit per target (default 3600)
#   -b DIR      run the fuzz_* programs in DIR/bin (a copy of build/asan's bin and lib) instead of
#               building them: a campaign of hours keeps its programs while the tree is rebuilt
#   TARGET      fourdo, off4, ... (default: every target in tests/fuzz/CMakeLists.txt)
#
# The growing corpus of each target is kept in build/asan/fuzz-long/<target>/corpus, so a second
# run goes on from the first; the seeds in tests/fuzz/corpus are read, never written. One target
# runs at a time (libFuzzer is single-threaded), so the machine keeps a core for other work.
set -euo pipefail
cd "$(dirname "$0")/.."
source=$PWD

runs=10000000
seconds=3600
programs=
while getopts "n:t:b:h" option; do
    case "$option" in
    n) runs=$OPTARG ;;
    t) seconds=$OPTARG ;;
    b) programs=$(cd "$OPTARG" && pwd)/bin ;;
    *)
        sed -n '2,18p' "$0" | sed 's/^# \{0,1\}//'
        exit 2
        ;;
    esac
done
shift $((OPTIND - 1))
if (($#)); then
    targets=("$@")
else
    mapfile -t targets < <(sed -n 's/^fourveo_add_fuzz_target(\([a-z0-9_]*\) .*/\1/p' tests/fuzz/CMakeLists.txt)
fi

# The build: the asan preset (Clang, ASan + UBSan, FOURVEO_FUZZ=ON), ccache as studio.sh uses it.
if [ -z "$programs" ]; then
    export CCACHE_BASEDIR="$source" CCACHE_NOHASHDIR=1
    if [ ! -f build/asan/build.ninja ]; then
        cmake --preset asan >/dev/null
    fi
    build_targets=()
    for target in "${targets[@]}"; do
        build_targets+=("fuzz_$target")
    done
    cmake --build --preset asan --target "${build_targets[@]}"
    programs=$source/build/asan/bin
fi

# What the presets set for the sanitizers, so a report ends the run as it does under ctest.
options=$(python3 -c '
import json, sys
for preset in json.load(open("CMakePresets.json"))["configurePresets"]:
    if preset["name"] == "asan":
        for name, value in preset.get("environment", {}).items():
            print(f"{name}={value}")')
while IFS= read -r line; do
    export "${line?}"
done <<<"$options"

printf '%-16s %12s %9s %8s %8s  %s\n' target executions "exec/s" "cov:" "ft:" crash
status=0
for target in "${targets[@]}"; do
    work=build/asan/fuzz-long/$target
    mkdir -p "$work/corpus" "$work/crashes"
    rm -f "$work/crashes/"*
    dict=()
    if [ -f "tests/fuzz/$target.dict" ]; then
        dict=("-dict=tests/fuzz/$target.dict")
    fi
    log=$work/fuzz.log
    failed=0
    # New inputs go into the first folder (the kept corpus); the seeds are only read.
    if "$programs/fuzz_$target" -runs="$runs" -max_total_time="$seconds" -timeout=20 \
        -rss_limit_mb=2048 -max_len=8192 -print_final_stats=1 "${dict[@]}" \
        -artifact_prefix="$work/crashes/" "$work/corpus" "tests/fuzz/corpus/$target" \
        >"$log" 2>&1; then
        :
    else
        failed=1
        status=1
    fi
    executions=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
    speed=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
    cov=$(grep -o 'cov: [0-9]*' "$log" | tail -1 | cut -d' ' -f2)
    ft=$(grep -o 'ft: [0-9]*' "$log" | tail -1 | cut -d' ' -f2)
    crash=-
    for found in "$work/crashes/"*; do
        [ -e "$found" ] || continue
        # libFuzzer's slow-unit-* is the slowest input so far, not a failure (a process paused or
        # starved of CPU makes one); a real hang is a timeout-* (-timeout=20).
        case "$(basename "$found")" in slow-unit-*) continue ;; esac
        status=1
        copy=tests/fuzz/corpus/$target/$(basename "$found")
        cp "$found" "$copy"
        crash="$copy (log: $log)"
    done
    if [ "$crash" = - ] && [ "$failed" -ne 0 ]; then
        crash="the fuzzer failed without leaving an input (log: $log)"
    fi
    printf '%-16s %12s %9s %8s %8s  %s\n' "$target" "${executions:-?}" "${speed:-?}" \
        "${cov:-?}" "${ft:-?}" "$crash"
done
exit "$status"
