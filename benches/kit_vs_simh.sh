#!/usr/bin/env bash
# Kit jobs side by side: `ibm650 run JOB.toml` (drum timing on) and, when SIMH is given, the
# reference simulator Open SIMH i650 running the same kit script (the job file's first comment
# line, e.g. `# run_soap4.ini soap/soap4_src.txt`), each in a fresh scratch copy of the kit's
# sw/ (the copy is not timed). Min wall and CPU (user + sys) seconds of RUNS runs each, whole
# processes on both sides; with SIMH, the output files of both runs must be identical.
#
#   benches/kit_vs_simh.sh                     # the four jobs with reference outputs, ours alone
#   SIMH=/path/to/i650 benches/kit_vs_simh.sh  # both sides
#   benches/kit_vs_simh.sh all                 # all 18 kit jobs
#   benches/kit_vs_simh.sh it_example1 ...     # named jobs
#   RUNS=5 KIT=../shared/kit                   # defaults
#
# Without SIMH, our outputs are compared with ../shared/kit/reference/JOB/ where it exists.
set -euo pipefail
cd "$(dirname "$0")/.."
RUNS=${RUNS:-5}
KIT=${KIT:-../shared/kit}
SIMH=${SIMH:-}
[ -d "$KIT/sw" ] || { echo "no kit at $KIT (KIT=...)" >&2; exit 2; }
KIT=$(cd "$KIT" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

cargo build -q --release --bin ibm650
ours_bin=$PWD/target/release/ibm650

if [ $# -eq 0 ]; then
  set -- soap4_build_from_source soap4_tap_lib supersoap_drum_example supersoap_ramac_build_and_example
elif [ "$1" = all ]; then
  set -- $(cd "$KIT/jobs" && ls *.toml | sed 's/\.toml$//')
fi

# a fresh scratch copy of sw/ with the job as job.toml, in $work/$1
fresh() {
  rm -rf "${work:?}/$1"
  cp -r "$KIT/sw" "$work/$1" && chmod -R u+w "$work/$1"
  cp "$KIT/jobs/$2.toml" "$work/$1/job.toml"
}

# min over RUNS of wall and user+sys seconds of a command run in a fresh copy ($1 = tag,
# $2 = job, rest = command); prints "wall cpu"; the last run's copy stays in $work/$tag
time_min() {
  local tag=$1 job=$2 best_w="" best_c=""
  shift 2
  for _ in $(seq "$RUNS"); do
    fresh "$tag" "$job"
    local rc=0
    (cd "$work/$tag" && /usr/bin/time -f "%e %U %S" -o "$work/time" "$@" >"$work/$tag.out" 2>&1 </dev/null) || rc=$?
    echo "$rc" >"$work/$tag.rc"
    local w c
    w=$(tail -1 "$work/time" | awk '{printf "%.3f", $1}')
    c=$(tail -1 "$work/time" | awk '{printf "%.3f", $2 + $3}')
    if [ -z "$best_w" ] || awk "BEGIN{exit !($w < $best_w)}"; then best_w=$w; fi
    if [ -z "$best_c" ] || awk "BEGIN{exit !($c < $best_c)}"; then best_c=$c; fi
  done
  echo "$best_w $best_c"
}

printf '%-36s %14s %9s %9s %9s %9s %8s\n' job instructions "ours wall" "ours cpu" "SIMH wall" "SIMH cpu" ratio
tw_o=0; tw_s=0
for job in "$@"; do
  read -r ow oc < <(time_min ours "$job" "$ours_bin" run job.toml)
  n=$(grep -ao 'total: [0-9]* instructions' "$work/ours.out" | tr -dc 0-9 || true)
  [ "$(cat "$work/ours.rc")" = 0 ] || { echo "FAILED $job:" >&2; cat "$work/ours.out" >&2; exit 1; }
  ref="$KIT/reference/$job"
  if [ -d "$ref" ]; then # our outputs against the reference's
    for f in "$ref"/*; do
      name=$(basename "$f"); [ "$name" = steps.json ] && continue
      out=${name//__//}
      if [ "${out%.gz}" != "$out" ]; then
        gzip -dc "$f" | cmp -s - "$work/ours/${out%.gz}" || { echo "MISMATCH $job: ${out%.gz}" >&2; exit 1; }
      else
        cmp -s "$f" "$work/ours/$out" || { echo "MISMATCH $job: $out" >&2; exit 1; }
      fi
    done
  fi
  sw="" sc="" ratio=-
  if [ -n "$SIMH" ]; then
    read -r -a script < <(sed -n '1s/^# *//p' "$KIT/jobs/$job.toml")
    read -r sw sc < <(time_min simh "$job" "$SIMH" "${script[@]}")
    # every file the two runs wrote or changed must agree
    (cd "$work/ours" && find . -type f -newer job.toml ! -name job.toml | sort) >"$work/changed"
    while read -r f; do
      cmp -s "$work/ours/$f" "$work/simh/$f" || echo "DIFFERS $job: $f (ours vs SIMH)" >&2
    done <"$work/changed"
    ratio=$(awk "BEGIN{printf \"%.1fx\", $sw / $ow}")
    tw_s=$(awk "BEGIN{print $tw_s + $sw}")
  fi
  tw_o=$(awk "BEGIN{print $tw_o + $ow}")
  printf '%-36s %14s %9s %9s %9s %9s %8s\n' "$job" "${n:-?}" "$ow" "$oc" "${sw:--}" "${sc:--}" "$ratio"
done
printf '%-36s %14s %9s %9s %9s\n' total "" "$tw_o" "" "$([ -n "$SIMH" ] && echo "$tw_s" || echo -)"
