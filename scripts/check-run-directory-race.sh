#!/usr/bin/env bash
# The run-directory race of docs/cli.md (*Run directories*), repeated: `cellbreak fem` and,
# DELAY seconds later, `cellbreak dem` into one directory (and the other order), TRIALS
# times each. Every trial must end with exactly one run done (exit 0) and the other
# refused (exit 2, one line), the directory holding the winner's result.json and no VTK
# file of the loser's method. Prints the counts; exit 1 on any trial that breaks this.
# Usage: scripts/check-run-directory-race.sh [CELLBREAK] [TRIALS] [DELAY]
set -u
exe=${1:-build/release/app/cellbreak}
trials=${2:-100}
delay=${3:-0.2}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$exe" sample --cells 12 --lloyd 5 -o "$work/s.json" >/dev/null || exit 2
bad=0
for order in fem-dem dem-fem; do
  first=${order%-*} second=${order#*-}
  ok=0
  for ((k = 0; k < trials; ++k)); do
    out="$work/mix_${order}_$k"
    "$exe" "$first" "$work/s.json" -o "$out" >"$work/a.out" 2>"$work/a.err" &
    a=$!
    sleep "$delay"
    "$exe" "$second" "$work/s.json" -o "$out" >"$work/b.out" 2>"$work/b.err"
    eb=$?
    wait "$a"
    ea=$?
    if [[ $ea == 0 && $eb == 2 ]]; then winner=$first loser_err=$work/b.err
    elif [[ $ea == 2 && $eb == 0 ]]; then winner=$second loser_err=$work/a.err
    else echo "$order trial $k: exit codes $ea $eb"; bad=$((bad + 1)); continue; fi
    method=$(sed -n 's/.*"method": *"\([a-z]*\)".*/\1/p' "$out/result.json" | head -1)
    if [[ $winner == fem ]]; then stray=$(ls "$out/vtk" | grep -c -E '^(cells_|bonds_|dem\.pvd)')
    else stray=$(ls "$out/vtk" | grep -c -E '^(solution_|fem\.pvd)'); fi
    if [[ $method != "$winner" || $stray != 0 || $(wc -l <"$loser_err") != 1 ]]; then
      echo "$order trial $k: winner $winner, result.json of '$method', $stray stray files"
      bad=$((bad + 1))
      continue
    fi
    ok=$((ok + 1))
    rm -rf "$out"
  done
  echo "$order (delay $delay s): $ok of $trials trials with exactly one run and no data lost"
done
[[ $bad == 0 ]]
