#!/usr/bin/env bash
# Side-by-side speed of this emulator (drum timing on) and the reference simulator Open SIMH
# i650 in its untimed FAST mode, on the benchmark programs of benches/workloads and the kit's
# SOAP II self-assembly. Min CPU (user + sys) of RUNS runs each; the instruction counts (and,
# for the card and SOAP jobs, the punched decks) must agree.
#
#   SIMH=/path/to/i650 benches/vs_simh.sh        # the table, both sides
#   benches/vs_simh.sh                           # without SIMH: our figures alone
#   RUNS=5 CARDS=100000 KIT=../shared/kit ...    # defaults (CARGO_TARGET_DIR is honoured)
#
# Our loops are timed in-process (the run only: thread CPU, `examples/workload.rs`); SIMH's as
# the whole process minus the CPU of a script that only starts and exits. The jobs (cards,
# SOAP) are whole processes on both sides (`ibm650 run`, `i650 script.ini`).
set -euo pipefail
cd "$(dirname "$0")/.."
RUNS=${RUNS:-5}
CARDS=${CARDS:-100000}
KIT=${KIT:-../shared/kit}
SIMH=${SIMH:-}
work=$(mktemp -d)
# the jobs' kit: decks (kit:…) from the kit's decks folder beside it
if [ -z "${IBM650_KIT:-}" ] && [ -d "$KIT/../decks" ]; then
  IBM650_KIT=$(realpath "$KIT/../decks")
  export IBM650_KIT
fi
trap 'rm -rf "$work"' EXIT

cargo build -q --release --example workload --bin ibm650
bin=${CARGO_TARGET_DIR:-target}/release
workload=$bin/examples/workload

# min over RUNS of user+sys seconds of a command (its output to $work/out), from the kernel's
# per-process accounting (python3's getrusage: /usr/bin/time's 10 ms steps are too coarse)
cpu_min() {
  python3 - "$RUNS" "$work/out" "$@" <<'PY'
import resource, subprocess, sys
runs, out, cmd = int(sys.argv[1]), sys.argv[2], sys.argv[3:]
best = None
for _ in range(runs):
    r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    with open(out, "wb") as f:
        subprocess.run(cmd, stdin=subprocess.DEVNULL, stdout=f, stderr=subprocess.STDOUT)
    r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    t = (r1.ru_utime - r0.ru_utime) + (r1.ru_stime - r0.ru_stime)
    best = t if best is None else min(best, t)
print(f"{best:.4f}")
PY
}

simh_time() { grep -a '^Time:' "$1" | tail -1 | awk '{print $2}'; }

base=0
if [ -n "$SIMH" ]; then
  printf 'exit\n' >"$work/empty.ini"
  base=$(cpu_min "$SIMH" "$work/empty.ini")
fi

printf '%-12s %14s %12s %12s %12s %8s\n' workload instructions "ours s" "ours M/s" "SIMH s" ratio
row() { # name instructions ours_s simh_s
  local mps ratio
  mps=$(awk "BEGIN{printf \"%.1f\", $2 / $3 / 1e6}")
  if [ -n "$4" ]; then ratio=$(awk "BEGIN{printf \"%.1fx\", $4 / $3}"); else ratio=-; fi
  printf '%-12s %14s %12s %12s %12s %8s\n' "$1" "$2" "$3" "$mps" "${4:--}" "$ratio"
}

for name in $($workload list | cut -f1); do
  read -r _ stop n wt ours < <($workload run "$name" "$RUNS")
  simh_s=""
  if [ -n "$SIMH" ]; then
    $workload simh "$name" >"$work/$name.ini"
    raw=$(cpu_min "$SIMH" "$work/$name.ini")
    got=$(simh_time "$work/out")
    if [ "$got" != "$n" ]; then echo "MISMATCH $name: SIMH Time $got, ours $n" >&2; exit 1; fi
    simh_s=$(awk "BEGIN{printf \"%.4f\", $raw - $base}")
  fi
  row "$name" "$n" "$ours" "$simh_s"
done

# the card job: whole processes, decks compared
$workload card-job "$work/cards" "$CARDS"
ibm650=$(realpath "$bin/ibm650")
(cd "$work/cards" && cpu_min "$ibm650" run job.toml --out out >"$work/cards.ours")
ours=$(cat "$work/cards.ours")
n=$(grep -ao 'total: [0-9]* instructions' "$work/out" | tr -dc 0-9)
simh_s=""
if [ -n "$SIMH" ]; then
  (cd "$work/cards" && cpu_min "$SIMH" simh.ini >"$work/cards.simh" && cp "$work/out" "$work/cards.simh.out")
  cmp -s "$work/cards/out/punched.dck" "$work/cards/simh_punched.dck" \
    || { echo "MISMATCH cards: punched decks differ" >&2; exit 1; }
  simh_s=$(cat "$work/cards.simh")
fi
row "cards" "$n" "$ours" "$simh_s"

# SOAP II assembling itself (the kit's build_soap_from_source.ini)
if [ -d "$KIT/sw" ]; then
  job=$PWD/tests/jobs/soap2_build_from_source.toml
  ours=$(cpu_min "$bin/ibm650" run "$job" --out "$work/soap")
  n=$(grep -ao '[0-9]* instructions' "$work/out" | head -1 | tr -dc 0-9 || true)
  simh_s=""
  if [ -n "$SIMH" ]; then
    cp -r "$KIT/sw" "$work/sw" && chmod -R u+w "$work/sw"
    printf 'set cpu fast\ndo build_soap_from_source.ini\nshow time\nexit\n' >"$work/sw/fast.ini"
    (cd "$work/sw" && cpu_min "$SIMH" fast.ini >"$work/soap.simh")
    cmp -s "$work/sw/deck_out.dck" "$work/soap/deck_out.dck" \
      || { echo "MISMATCH soap-self: punched decks differ" >&2; exit 1; }
    simh_s=$(cat "$work/soap.simh")
  fi
  row "soap-self" "$n" "$ours" "$simh_s"
else
  echo "(no kit at $KIT: SOAP II self-assembly skipped)"
fi
