#!/usr/bin/env bash
# pipelines/blocking/run.sh keeps finished runs and reuses them: --keep-only
# copies the four small files of every finished run (and nothing of a run
# without summary.txt) into --results; a later run.sh copies them into a new
# output folder before the studies start, leaves a run the folder already
# has alone, and --fresh copies nothing. The studies are a stub here that
# only lists what it finds.
set -euo pipefail
run_sh=$1
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
fail() { echo "check_blocking_results: $*" >&2; exit 1; }
out=$work/out; res=$work/results
mkdir -p "$out/blocking_quick_immobilised/a_done/fields" "$out/blocking_quick_immobilised/b_running"
for f in config.toml units.toml summary.txt timeseries.csv; do echo "$f of a" > "$out/blocking_quick_immobilised/a_done/$f"; done
echo big > "$out/blocking_quick_immobilised/a_done/fields/f_0.vti"
echo "config of b" > "$out/blocking_quick_immobilised/b_running/config.toml"
"$run_sh" --quick --keep-only -o "$out" --results "$res" > "$work/keep.log"
grep -q "immobilised: 1 finished runs kept" "$work/keep.log" || fail "keep-only said: $(cat "$work/keep.log")"
[ "$(cd "$res/quick_immobilised" && find . -type f | sort | tr '\n' ' ')" = \
  "./a_done/config.toml ./a_done/summary.txt ./a_done/timeseries.csv ./a_done/units.toml " ] ||
  fail "kept files: $(cd "$res" && find . -type f)"
# The stub study: lists the run folders of its output folder.
cat > "$work/stub" <<'STUB'
#!/usr/bin/env bash
[ "$1" = study ] || exit 9
mkdir -p "$4" && ls "$4" > "$4.list"
STUB
chmod +x "$work/stub"
"$run_sh" --quick --clogsim "$work/stub" -o "$work/new" --results "$res" > "$work/reuse.log"
grep -q "immobilised: 1 runs measured before" "$work/reuse.log" || fail "reuse said: $(cat "$work/reuse.log")"
[ "$(cat "$work/new/blocking_quick_immobilised.list")" = "a_done" ] || fail "the study saw: $(cat "$work/new/blocking_quick_immobilised.list")"
cmp -s "$res/quick_immobilised/a_done/summary.txt" "$work/new/blocking_quick_immobilised/a_done/summary.txt" || fail "summary not copied"
# A run the output folder has is left alone.
echo "local" > "$work/new/blocking_quick_immobilised/a_done/summary.txt"
"$run_sh" --quick --clogsim "$work/stub" -o "$work/new" --results "$res" > /dev/null
[ "$(cat "$work/new/blocking_quick_immobilised/a_done/summary.txt")" = local ] || fail "a local run was overwritten"
"$run_sh" --quick --fresh --clogsim "$work/stub" -o "$work/fresh" --results "$res" > /dev/null
[ ! -e "$work/fresh/blocking_quick_immobilised/a_done" ] || fail "--fresh copied a kept run"
# The default map keeps its runs in results/<reading>, the large one in
# results/large_<reading>; each box has its own output folders.
mkdir -p "$res/immobilised/d_done"
for f in config.toml units.toml summary.txt timeseries.csv; do echo "$f of d" > "$res/immobilised/d_done/$f"; done
"$run_sh" --clogsim "$work/stub" -o "$work/def" --results "$res" > /dev/null
[ "$(cat "$work/def/blocking_immobilised.list")" = "d_done" ] || fail "the default map saw: $(cat "$work/def/blocking_immobilised.list")"
"$run_sh" --large --clogsim "$work/stub" -o "$work/def" --results "$res" > /dev/null
[ -f "$work/def/blocking_large_sliding.list" ] && [ ! -s "$work/def/blocking_large_sliding.list" ] ||
  fail "--large did not run into blocking_large_sliding, or saw runs of another box"
echo "check_blocking_results: ok"
