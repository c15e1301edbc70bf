#!/bin/sh
# One bounded libFuzzer run, for ctest (fuzz/CMakeLists.txt):
#   run_fuzzer.sh FUZZER SEED_DIR WORK_DIR SECONDS RSS_MB
# Fuzzes WORK_DIR/corpus (the seeds copied in; what earlier runs found stays), crashes
# land in WORK_DIR/artifacts/. Fails when the fuzzer finds a crash, a leak or a timeout.
set -eu
fuzzer=$1 seeds=$2 work=$3 seconds=$4 rss=$5
mkdir -p "$work/corpus" "$work/artifacts"
cp -R "$seeds/." "$work/corpus/"
rc=0
"$fuzzer" -max_total_time="$seconds" -rss_limit_mb="$rss" -timeout=10 -print_final_stats=1 \
  -artifact_prefix="$work/artifacts/" "$work/corpus" >"$work/last_run.log" 2>&1 || rc=$?
tail -n 25 "$work/last_run.log"
if [ "$rc" -ne 0 ]; then
  echo "$(basename "$fuzzer"): FAILED (exit $rc); the input is in $work/artifacts/ (full log: $work/last_run.log)."
  echo "Reproduce: $fuzzer $work/artifacts/<file>"
  exit 1
fi
grep -E "^(stat::number_of_executed_units|stat::average_exec_per_sec)" "$work/last_run.log" || true
