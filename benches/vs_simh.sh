#!/usr/bin/env bash
# Side-by-side speed of this emulator (drum timing on) and the reference simulator Open SIMH
# i650 in its untimed FAST mode, on the benchmark programs of benches/workloads and the kit's
# SOAP II self-assembly; the instruction counts (and, for the card and SOAP jobs, the punched
# decks) must agree.
#
#   SIMH=/path/to/i650 benches/vs_simh.sh        # the table, both sides
#   benches/vs_simh.sh                           # without SIMH: our figures alone
#   RUNS=5 CARDS=100000 KIT=../shared/kit ...    # defaults (CARGO_TARGET_DIR is honoured)
#
# Paired rounds: each of RUNS rounds runs ours once, then SIMH once, then (for the loops) SIMH
# on a script that only starts and exits, one right after the other, and takes that round's
# ratio; the table gives each side's minimum CPU over the rounds and the MEDIAN of the
# rounds' ratios with their range. The host's speed moves by a third between minutes (both
# sides' times move together), so a ratio of minima taken in different minutes says little;
# adjacent runs see the same host.
#
# Our loops are timed in-process (the run only: thread CPU, `examples/workload.rs`); SIMH's as
# the whole process minus the CPU of the empty script of the same round (SIMH spends about
# half a second calibrating its instruction rate at every start). The jobs (cards, SOAP) are whole
# processes on both sides (`ibm650 run`, `i650 script.ini`), nothing subtracted.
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

# Paired rounds (see the head): `paired OUT OURS_MODE -- OURS... [-- SIMH... [-- BASE...]]`,
# OURS_MODE `inproc` (our time is the last field of the command's first output line) or
# `process` (its CPU); prints "ours_min simh_net_min ratio_median ratio_lo ratio_hi" (or just
# ours_min without SIMH). Each command's output of the last round is left in OUT.ours,
# OUT.simh.
paired() {
  python3 - "$RUNS" "$@" <<'PY'
import resource, statistics, subprocess, sys
runs, out, mode, rest = int(sys.argv[1]), sys.argv[2], sys.argv[3], sys.argv[4:]
cmds, cur = [], None
for a in rest:
    if a == "--":
        cur = []
        cmds.append(cur)
    else:
        cur.append(a)
def cpu(cmd, path):
    r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    with open(path, "wb") as f:
        subprocess.run(cmd, stdin=subprocess.DEVNULL, stdout=f, stderr=subprocess.STDOUT)
    r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    return (r1.ru_utime - r0.ru_utime) + (r1.ru_stime - r0.ru_stime)
ours, simh, ratios = [], [], []
for _ in range(runs):
    t = cpu(cmds[0], out + ".ours")
    if mode == "inproc":
        t = float(open(out + ".ours").readline().split()[-1])
    ours.append(t)
    if len(cmds) > 1:
        s = cpu(cmds[1], out + ".simh")
        if len(cmds) > 2:
            s -= cpu(cmds[2], out + ".base")
        simh.append(s)
        ratios.append(s / t)
if ratios:
    print(f"{min(ours):.4f} {min(simh):.4f} {statistics.median(ratios):.1f} "
          f"{min(ratios):.1f} {max(ratios):.1f}")
else:
    print(f"{min(ours):.4f}")
PY
}

simh_time() { grep -a '^Time:' "$1" | tail -1 | awk '{print $2}'; }

if [ -n "$SIMH" ]; then
  printf 'exit\n' >"$work/empty.ini"
fi

printf '%-12s %14s %10s %10s %10s %8s %12s\n' workload instructions "ours s" "ours M/s" \
  "SIMH s" ratio "ratio range"
row() { # name instructions ours_s [simh_s median lo hi]
  local mps
  mps=$(awk "BEGIN{printf \"%.1f\", $2 / $3 / 1e6}")
  if [ -n "${4:-}" ]; then
    printf '%-12s %14s %10s %10s %10s %7sx %12s\n' "$1" "$2" "$3" "$mps" "$4" "$5" "$6-$7x"
  else
    printf '%-12s %14s %10s %10s %10s %8s %12s\n' "$1" "$2" "$3" "$mps" - - -
  fi
}

# `simh ARGS...`: the SIMH side of a `paired` call (nothing without SIMH)
simh() { if [ -n "$SIMH" ]; then printf '%s\0' -- "$SIMH" "$@"; fi; }

for name in $($workload list | cut -f1); do
  [ -z "$SIMH" ] || $workload simh "$name" >"$work/$name.ini"
  mapfile -d '' side < <(simh "$work/$name.ini" -- "$SIMH" "$work/empty.ini")
  read -r ours simh_s med lo hi < <(paired "$work/$name" inproc -- "$workload" run "$name" 1 \
    "${side[@]}")
  read -r _ _ n _ _ <"$work/$name.ours"
  if [ -n "$SIMH" ] && [ "$(simh_time "$work/$name.simh")" != "$n" ]; then
    echo "MISMATCH $name: SIMH Time $(simh_time "$work/$name.simh"), ours $n" >&2
    exit 1
  fi
  row "$name" "$n" "$ours" "${simh_s:-}" "${med:-}" "${lo:-}" "${hi:-}"
done

# the card job: whole processes, decks compared
$workload card-job "$work/cards" "$CARDS"
ibm650=$(realpath "$bin/ibm650")
cd "$work/cards"
mapfile -d '' side < <(simh simh.ini)
read -r ours simh_s med lo hi < <(paired "$work/cards" process \
  -- "$ibm650" run job.toml --out out "${side[@]}")
if [ -n "$SIMH" ] && ! cmp -s out/punched.dck simh_punched.dck; then
  echo "MISMATCH cards: punched decks differ" >&2
  exit 1
fi
cd - >/dev/null
n=$(grep -ao 'total: [0-9]* instructions' "$work/cards.ours" | tr -dc 0-9)
row cards "$n" "$ours" "${simh_s:-}" "${med:-}" "${lo:-}" "${hi:-}"

# SOAP II assembling itself (the kit's build_soap_from_source.ini)
if [ -d "$KIT/sw" ]; then
  job=$PWD/tests/jobs/soap2_build_from_source.toml
  mkdir -p "$work/sw"
  if [ -n "$SIMH" ]; then
    cp -r "$KIT/sw/." "$work/sw" && chmod -R u+w "$work/sw"
    printf 'set cpu fast\ndo build_soap_from_source.ini\nshow time\nexit\n' >"$work/sw/fast.ini"
  fi
  cd "$work/sw"
  mapfile -d '' side < <(simh fast.ini)
  read -r ours simh_s med lo hi < <(paired "$work/soap" process \
    -- "$ibm650" run "$job" --out "$work/soap.out" "${side[@]}")
  cd - >/dev/null
  if [ -n "$SIMH" ] && ! cmp -s "$work/sw/deck_out.dck" "$work/soap.out/deck_out.dck"; then
    echo "MISMATCH soap-self: punched decks differ" >&2
    exit 1
  fi
  n=$(grep -ao '[0-9]* instructions' "$work/soap.ours" | head -1 | tr -dc 0-9 || true)
  row soap-self "$n" "$ours" "${simh_s:-}" "${med:-}" "${lo:-}" "${hi:-}"
else
  echo "(no kit at $KIT: SOAP II self-assembly skipped)"
fi
