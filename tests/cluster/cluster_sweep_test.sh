#!/usr/bin/env bash
# Issue 18: a sweep run point by point through a real external engine gives the bytes of
# `bcisim sweep -j 2` on one machine.
#   cluster_sweep_test.sh slurm    BCISIM SOURCE_DIR
#   cluster_sweep_test.sh parallel BCISIM SOURCE_DIR
# Both compute the reference `bcisim sweep regression/plant.yaml --grid analysis.gain=0.5,1,2,3
# -j 2`, then
#   slurm:    start a single-node Slurm cluster on 127.0.0.1 in a temporary directory
#             (scripts/slurm/local-cluster: munged, slurmctld, slurmd of Debian's slurm-wlm),
#             run the sweep through scripts/slurm/submit --max-running 2 --wait (job array +
#             afterok collect job), compare; again with task 3 cancelled: submit --wait exits 1
#             naming point 3, no sweep.csv; resubmitting the planned directory recomputes only
#             point 3, and the result compares; stop the cluster.
#             Needs root (slurmd): exits 77 (ctest: Skipped) otherwise.
#   parallel: plan, run points.txt through GNU parallel -j 2 with a joblog, collect, compare;
#             run again with --resume (parallel runs nothing), then delete one point and run
#             without --resume (bcisim skips the complete points, recomputes the deleted one).
# "Compare": sweep.csv and sweep.json cmp-identical, the same point directories, every
# points/*/metrics.json cmp-identical, and diff -r of the whole points/ tree empty. Prints the
# seconds of each stage ("timing:" lines in the ctest log).
set -euo pipefail
(($# == 3)) || { echo "usage: $0 slurm|parallel BCISIM SOURCE_DIR" >&2; exit 2; }
mode=$1
bcisim=$(realpath -- "$2")
src=$(realpath -- "$3")
case "$mode" in slurm | parallel) ;; *) echo "$0: mode must be slurm or parallel, not '$mode'" >&2; exit 2 ;; esac
scenario=$src/scenarios/regression/plant.yaml
grid=(--grid 'analysis.gain=0.5,1,2,3')

if [[ "$mode" == slurm && $(id -u) -ne 0 ]]; then
  echo "SKIPPED: the Slurm test starts slurmd, which must run as root (run ctest as root)" >&2
  exit 77
fi
PATH=$PATH:/usr/sbin:/sbin
needed=(parallel)
[[ "$mode" == slurm ]] && needed=(munged slurmctld slurmd sbatch squeue scontrol sinfo)
for tool in "${needed[@]}"; do
  command -v "$tool" >/dev/null || {
    echo "FAIL: $tool not found: install slurm-wlm, munge and parallel (scripts/setup --tests)" >&2
    exit 1
  }
done

tmp=$(mktemp -d /tmp/bcisim-cluster.XXXXXX)
chmod 0711 "$tmp"  # munged wants the directories above its socket searchable by all
cluster=$tmp/cluster
submit_pid=
cleanup() {
  local rc=$?
  [[ -n "$submit_pid" ]] && kill "$submit_pid" 2>/dev/null  # a submit --wait still polling
  if [[ -f "$cluster/slurm.conf" ]]; then
    if ((rc != 0)); then
      for f in "$cluster"/log/slurmctld.log "$cluster"/log/slurmd.log "$tmp"/slurm/logs/*.out "$tmp"/slurm/logs/collect.log; do
        [[ -f "$f" ]] && { echo "--- last lines of $f" >&2; tail -n 15 "$f" >&2; }
      done
    fi
    "$src/scripts/slurm/local-cluster" stop "$cluster" || true
  fi
  rm -rf "$tmp"
  exit "$rc"
}
trap cleanup EXIT
trap 'exit 130' INT
trap 'exit 143' TERM

fail() { echo "FAIL: $*" >&2; exit 1; }
usec() { local t=${EPOCHREALTIME/[.,]/}; echo $((10#$t)); }  # microseconds since the epoch
seconds() { printf '%d.%02d' $(($1 / 1000000)) $(($1 % 1000000 / 10000)); }
t_start=$(usec)
stage_start=$t_start
timing() {  # stage name: seconds since the previous stage
  local now
  now=$(usec)
  printf 'timing: %-52s %6s s\n' "$1" "$(seconds $((now - stage_start)))"
  stage_start=$now
}
# name and inode and mtime of every file and directory under DIR/points (a rewrite shows).
snapshot() { (cd "$1/points" && find . -mindepth 1 -printf '%p %i %T@\n' | LC_ALL=C sort); }
without() { awk -v v="./$1" '$1 != v && index($1, v "/") != 1'; }  # a snapshot but one point
compare() {  # DIR: the same bytes as the reference
  local d=$1 p
  for f in sweep.csv sweep.json; do
    cmp "$tmp/ref/$f" "$d/$f" || fail "$d/$f differs from the local sweep's"
  done
  diff <(cd "$tmp/ref/points" && ls) <(cd "$d/points" && ls) >&2 ||
    fail "$d/points/ holds other point directories than the local sweep"
  for p in "$tmp/ref/points"/*/; do
    p=$(basename "$p")
    cmp "$tmp/ref/points/$p/metrics.json" "$d/points/$p/metrics.json" ||
      fail "points/$p/metrics.json differs from the local sweep's"
  done
  diff -r "$tmp/ref/points" "$d/points" >&2 || fail "$d/points/ differs from the local sweep's (diff -r above)"
  echo "ok: $d: sweep.csv, sweep.json and all $(ls "$d/points" | wc -l) points byte-identical to bcisim sweep -j 2"
}

# The reference: the local sweep, two points at a time.
"$bcisim" sweep "$scenario" "${grid[@]}" --out "$tmp/ref" -j 2 >"$tmp/ref.log" 2>&1 ||
  { cat "$tmp/ref.log" >&2; fail "the local reference sweep failed"; }
timing "local bcisim sweep -j 2 (4 points)"
npoints=$(ls "$tmp/ref/points" | wc -l)
((npoints == 4)) || fail "the reference sweep has $npoints points, expected 4"

if [[ "$mode" == slurm ]]; then
  "$src/scripts/slurm/local-cluster" start "$cluster"
  timing "local-cluster start (munged, slurmctld, slurmd)"
  # shellcheck disable=SC1091
  . "$cluster/env"
  d=$tmp/slurm
  "$src/scripts/slurm/submit" --max-running 2 --wait --bcisim "$bcisim" "$d" "$scenario" "${grid[@]}" ||
    fail "scripts/slurm/submit --wait exited $?"
  timing "submit --max-running 2 --wait (plan, array, collect)"
  compare "$d"
  ls "$d"/logs/slurm-*_*.out >/dev/null || fail "no task logs in $d/logs"

  # A task that does not complete (here: cancelled while pending, as a preempted or killed task
  # would be) leaves the collect job cancelled (afterok, --kill-on-invalid-dep) and submit --wait
  # exits 1 naming the point; resubmitting the planned directory recomputes that point only.
  d=$tmp/slurm-cancel
  "$src/scripts/slurm/submit" --max-running 2 --wait --bcisim "$bcisim" "$d" "$scenario" "${grid[@]}" \
    >"$tmp/submit.out" 2>"$tmp/submit.err" &
  submit_pid=$!
  for ((i = 0; i < 300; i++)); do
    [[ -s "$tmp/submit.out" ]] && break
    sleep 0.1
  done
  read -r array _ <"$tmp/submit.out" || fail "submit printed no job ids: $(cat "$tmp/submit.err")"
  # Task 3 cannot start before task 0 or 1 has ended (--max-running 2).
  scancel "${array}_3"
  rc=0
  wait "$submit_pid" || rc=$?
  submit_pid=
  cat "$tmp/submit.err" >&2
  ((rc == 1)) || fail "submit --wait exited $rc with a cancelled task, expected 1"
  grep -q "point 3 (task ${array}_3): CANCELLED" "$tmp/submit.err" || fail "submit --wait did not name the cancelled point 3"
  [[ ! -e "$d/sweep.csv" ]] || fail "a sweep.csv was written although point 3 never ran"
  timing "submit --wait with task 3 cancelled (exit 1)"
  before=$(snapshot "$d")
  victim=$(cd "$d/points" && find . -mindepth 1 -maxdepth 1 -name '003_*' -printf '%P\n')
  [[ -z "$victim" ]] || fail "point 3 ran although its task was cancelled"
  "$src/scripts/slurm/submit" --max-running 2 --wait --bcisim "$bcisim" "$d" >/dev/null ||
    fail "the resubmission exited $?"
  timing "resubmit the planned directory (--wait)"
  after=$(snapshot "$d")
  victim=$(cd "$d/points" && find . -mindepth 1 -maxdepth 1 -name '003_*' -printf '%P\n')
  diff <(without "$victim" <<<"$before") <(without "$victim" <<<"$after") >&2 ||
    fail "the resubmission rewrote complete points (name inode mtime above)"
  compare "$d"
  "$src/scripts/slurm/local-cluster" stop "$cluster"
  timing "local-cluster stop"
else
  d=$tmp/parallel
  "$bcisim" sweep "$scenario" "${grid[@]}" --out "$d" --plan >/dev/null
  (($(grep -c '' "$d/points.txt") == 4)) || fail "points.txt has not 4 lines"
  timing "bcisim sweep --plan"
  # The documented one-liner (README "Sweeps on a cluster").
  run_parallel() {  # extra parallel options...
    parallel --colsep '\t' -j 2 "$@" "$bcisim" sweep --out "$d" --point '{1}' :::: "$d/points.txt"
  }
  run_parallel --joblog "$d/logs/parallel.joblog" >"$tmp/parallel.log" 2>&1 ||
    { cat "$tmp/parallel.log" >&2; fail "GNU parallel exited $?"; }
  timing "parallel -j 2 over points.txt"
  (($(awk 'NR > 1 && $7 == 0' "$d/logs/parallel.joblog" | wc -l) == 4)) || fail "the joblog does not list 4 jobs with exit 0"
  "$bcisim" sweep --collect "$d" >/dev/null || fail "bcisim sweep --collect exited $?"
  timing "bcisim sweep --collect"
  compare "$d"

  # --resume: parallel skips every job of the joblog; nothing runs, nothing is rewritten.
  before=$(snapshot "$d")
  cp "$d/logs/parallel.joblog" "$tmp/joblog.before"
  run_parallel --joblog "$d/logs/parallel.joblog" --resume >"$tmp/parallel.log" 2>&1 ||
    { cat "$tmp/parallel.log" >&2; fail "parallel --resume exited $?"; }
  timing "parallel --resume (nothing to run)"
  cmp "$tmp/joblog.before" "$d/logs/parallel.joblog" || fail "parallel --resume ran jobs again (joblog changed)"
  [[ "$(snapshot "$d")" == "$before" ]] || fail "parallel --resume rewrote point directories"

  # A point lost after the joblog recorded it: parallel --resume would not rerun it (its job
  # succeeded), so run all points again: bcisim skips the complete ones.
  victim=$(cd "$d/points" && ls | sed -n 3p)
  rm -rf "${d:?}/points/$victim"
  run_parallel --joblog "$d/logs/parallel.rerun.joblog" >"$tmp/parallel.log" 2>&1 ||
    { cat "$tmp/parallel.log" >&2; fail "the rerun exited $?"; }
  timing "parallel rerun with one point deleted"
  after=$(snapshot "$d")
  diff <(without "$victim" <<<"$before") <(without "$victim" <<<"$after") >&2 ||
    fail "the rerun rewrote complete points (name inode mtime above)"
  [[ -f "$d/points/$victim/metrics.json" ]] || fail "the rerun did not recompute points/$victim"
  "$bcisim" sweep --collect "$d" >/dev/null || fail "bcisim sweep --collect after the rerun exited $?"
  compare "$d"
fi
# What the engines left in DIR (logs, joblogs) is all under logs/: the folder is still a sweep's,
# which a later local sweep or --plan of the same grid accepts (they refuse a folder holding anything else).
"$bcisim" sweep "$scenario" "${grid[@]}" --out "$d" --plan >/dev/null || fail "a --plan of the finished $mode sweep's folder exited $?"
printf 'timing: %-52s %6s s\n' "total ($mode)" "$(seconds $(($(usec) - t_start)))"
echo "PASS: $mode"
