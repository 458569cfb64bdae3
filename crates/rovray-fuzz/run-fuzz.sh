#!/usr/bin/env bash
# Runs each cargo-fuzz target for a fixed number of executions and prints
# a Markdown table of the counts for docs/reliability.md.
#   bash crates/rovray-fuzz/run-fuzz.sh [RUNS_PER_TARGET] [TARGET...]
# Needs the nightly toolchain and cargo-fuzz (cargo install cargo-fuzz).
# Seeds: the pov-tests scenes and, when installed, Debian's sample scenes;
# the corpora grow under target/fuzz-corpus, crashes land in
# target/fuzz-artifacts/<target>/ (copy them to crates/rovray-fuzz/regressions/).
# A unit slower than TIMEOUT seconds (default 60) counts as a hang; FUZZ_TAG
# names the log (target/fuzz-<target><tag>.log) so that runs can overlap.
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
runs="${1:-1000000}"
shift || true
targets=("$@")
timeout="${TIMEOUT:-60}"
tag="${FUZZ_TAG:-}"
[ ${#targets[@]} -eq 0 ] && targets=(lex parse generated render_ir)
fuzz_dir="$root/crates/rovray-fuzz/fuzz"
(cd "$fuzz_dir" && cargo +nightly fuzz build -O --fuzz-dir . >&2)
echo "| target | executions | seconds | crashes |"
echo "|---|---|---|---|"
for t in "${targets[@]}"; do
  corpus="$root/target/fuzz-corpus/$t"
  artifacts="$root/target/fuzz-artifacts/$t"
  mkdir -p "$corpus" "$artifacts"
  if [ -z "$(ls -A "$corpus")" ]; then
    cp "$root"/pov-tests/scenes/*.pov "$corpus"/
    if [ -d /usr/share/povray-3.7/scenes ]; then
      find /usr/share/povray-3.7/scenes -name '*.pov' -size -64k | while read -r f; do
        cp "$f" "$corpus/debian-$(echo "$f" | md5sum | cut -c1-12).pov"
      done
    fi
  fi
  log="$root/target/fuzz-$t$tag.log"
  start=$(date +%s)
  set +e
  (cd "$root" && "$fuzz_dir/target/x86_64-unknown-linux-gnu/release/$t" "$corpus" \
      -runs="$runs" -timeout="$timeout" -rss_limit_mb=4096 -max_len=8192 \
      -artifact_prefix="$artifacts/" -print_final_stats=1) > "$log" 2>&1
  status=$?
  set -e
  secs=$(( $(date +%s) - start ))
  done_runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' | tail -1)
  # slow-unit-* files are kept for a look, not failures.
  crashes=$(find "$artifacts" -name 'crash-*' -o -name 'timeout-*' -o -name 'oom-*' -o -name 'leak-*' | wc -l)
  echo "| $t | ${done_runs:-?} | $secs | $crashes (exit $status) |"
done
