# SPDX-License-Identifier: MIT
# What slurm_grid.sh and parallel_grid.sh share (sourced): the grid they shard and the check
# that a merged CSV is the unsharded grid's.
#
# The grid: 2 environments x 2 algorithms x 2 trials = 8 runs, under an iteration limit so
# that every column but the wall time (`seconds`) is deterministic, in 3 shards (3, 3 and 2
# runs: uneven on purpose).
GRID_ARGS=(--envs door-key,fork --algorithms sabpi,rrt --trials 2 --iterations 30)
GRID_SHARDS=3
GRID_RUNS=8

# The index (1-based) of column $2 in the CSV header line $1; nothing if absent.
csv_column() {
  tr ',' '\n' <<<"$1" | grep -n -x -F -- "$2" | cut -d: -f1
}

# check_same_grid MERGED REFERENCE [ROWS]: the two CSVs have one header and the same rows in
# the same order, the `seconds` column aside (whose values must still be numbers); with ROWS,
# exactly that many data rows. Prints a diff and fails otherwise.
check_same_grid() {
  local merged=$1 reference=$2 rows=${3:-} header col n bad
  header=$(head -n 1 "$reference")
  [[ "$(head -n 1 "$merged")" == "$header" ]] ||
    die "$merged has header '$(head -n 1 "$merged")', the unsharded grid '$header'"
  col=$(csv_column "$header" seconds)
  [[ -n "$col" ]] || die "$reference has no seconds column: '$header'"
  n=$(($(wc -l <"$merged") - 1))
  if [[ -n "$rows" ]] && ((n != rows)); then
    die "$merged has $n rows, expected $rows"
  fi
  ((n > 0)) || die "$merged has no rows"
  bad=$(cut -d, -f"$col" "$merged" | tail -n +2 | grep -v -E '^[0-9]+\.[0-9]{6}$' | head -n 1 || true)
  [[ -z "$bad" ]] || die "$merged: seconds value '$bad' is not a number with 6 decimals"
  if ! diff <(cut -d, -f"$col" --complement "$merged") \
    <(cut -d, -f"$col" --complement "$reference") >&2; then
    die "$merged differs from the unsharded grid $reference beyond the seconds column (diff above: < merged, > unsharded)"
  fi
  echo "  $merged: $n rows, equal to the unsharded grid but for the seconds column"
}
