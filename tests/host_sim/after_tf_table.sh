#!/usr/bin/env bash
# Prints docs/results.md's "After t_F" tables: m1 (max_after_transit_over_peak) and the input
# residual (max_input_after_over_peak) of the state law at the middle of the hold (the default),
# the plain law (hold_midpoint = off) and outlet feedback, then after_tf_over_peak of the first
# two; for P4, P5 and the paper's cases at T = 0.01, 0.005 and 0.001, t_end = 30, the default
# plant grid, 101 sensors for state feedback.
#
#     tests/host_sim/after_tf_table.sh HOST_SIM [JOBS]
#
# HOST_SIM is the host_sim executable (build/default/host_sim/cli/host_sim); JOBS runs in
# parallel (default 2).
set -euo pipefail

if [[ $# -lt 1 || ! -x $1 ]]; then
  echo "usage: $0 HOST_SIM [JOBS] (HOST_SIM: the host_sim executable)" >&2
  exit 2
fi
host_sim=$1
jobs=${2:-2}
configs=$(cd "$(dirname "$0")/configs" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

plants=(plant_p4 plant_p5 case_i case_ii)
names=(P4 P5 "paper (i)" "paper (ii)")
periods=(0.01 0.005 0.001)
kinds=(state plain outlet)

for plant in "${plants[@]}"; do
  for period in "${periods[@]}"; do
    for kind in "${kinds[@]}"; do
      config=$work/${plant}_${period}_${kind}.conf
      case $kind in
        state) sed -e "s/^period = .*/period = $period/" "$configs/${plant}_t010.conf" >"$config" ;;
        plain) { sed -e "s/^period = .*/period = $period/" "$configs/${plant}_t010.conf"
                 echo "hold_midpoint = off"; } >"$config" ;;
        outlet) sed -e "s/^period = .*/period = $period/" -e "s/^sensors = .*/feedback = outlet/" \
                  "$configs/${plant}_t010.conf" >"$config" ;;
      esac
      echo "$config"
    done
  done
done | xargs -P "$jobs" -I{} sh -c \
  '"$0" --config "$1" --scenario compensated --t-end 30 --out "${1%.conf}.out" >"${1%.conf}.log" 2>&1 ||
   { echo "host_sim failed on $1:" >&2; cat "${1%.conf}.log" >&2; exit 255; }' "$host_sim" {}

value() {  # value RUN KEY: KEY from RUN's summary.txt, to three digits (8.76e-4, 0.158)
  local line number
  line=$(grep "^$2 = " "$work/$1.out/summary.txt") || { echo "no $2 in $1" >&2; exit 1; }
  number=${line#* = }
  if awk -v v="$number" 'BEGIN { exit !(v < 0.01) }'; then
    printf '%.2e' "$number" | sed -e 's/e-0/e-/' -e 's/e+0/e/'
  else
    printf '%.3g' "$number"
  fi
}

echo "| plant | T | state m1 | state input residual | plain m1 | plain input residual | outlet m1 | outlet input residual |"
echo "|---|---|---|---|---|---|---|---|"
for i in "${!plants[@]}"; do
  for period in "${periods[@]}"; do
    row="| ${names[$i]} | $period |"
    for kind in "${kinds[@]}"; do
      run=${plants[$i]}_${period}_${kind}
      row+=" $(value "$run" max_after_transit_over_peak) | $(value "$run" max_input_after_over_peak) |"
    done
    echo "$row"
  done
done
echo
echo "| plant | T | state after_tf_over_peak | plain after_tf_over_peak |"
echo "|---|---|---|---|"
for i in "${!plants[@]}"; do
  for period in "${periods[@]}"; do
    echo "| ${names[$i]} | $period | $(value "${plants[$i]}_${period}_state" after_tf_over_peak) |" \
      "$(value "${plants[$i]}_${period}_plain" after_tf_over_peak) |"
  done
done
