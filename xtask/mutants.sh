#!/usr/bin/env bash
# Mutation check of `cargo xtask verify` (not part of CI): apply one
# deliberate fault at a time to a copy of the committed tree, run
# `xtask verify --quick` there, and list the claims that fail. A fault that
# no claim catches is a hole in the verification.
#
#   xtask/mutants.sh              # every mutant
#   xtask/mutants.sh fold metric  # some of them
#
# Every mutant is applied to a fresh copy at one path, target/mutants/tree
# (from `git archive HEAD`: commit first), built into its own target
# directory target/mutants/target (or $CARGO_TARGET_DIR; the first mutant
# builds the dependencies). Never share the checkout's target directory or
# use one copy path per mutant: cargo's fingerprints of workspace crates do
# not depend on the checkout's path, so a crate mutated in one copy would be
# taken as fresh in another. The archive's files carry the commit's time, so
# every file some mutant changes is touched after each extraction (the
# crates holding them rebuild for every mutant). The xtask binary is built
# with the test profile (as in CI).
# Output: target/mutants/summary.txt (a Markdown table: mutant, fault, claims that failed).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
work="$root/target/mutants"
export CARGO_TARGET_DIR="${CARGO_TARGET_DIR:-$work/target}"
mkdir -p "$work"

# name | file | sed expression | the fault in words
mutants=(
  "fold|crates/ldc-cube/src/curve.rs|s/1.0 - (1.0 - f).abs()/(1.0 - f).abs()/|a wrong fold: a reflecting axis folds y to 1 - tri(y) (mirrored)"
  "metric|crates/ldc-metric/src/spaces/surfaces.rs|s/SMatrix::<f64, 2, 2>::new(TAU \* TAU \* r \* r, 0.0/SMatrix::<f64, 2, 2>::new(1.001 * TAU * TAU * r * r, 0.0/|a perturbed metric: the torus's g11 0.1 % too large (the embedding unchanged)"
  "count|crates/ldc-discrepancy/src/star/input.rs|s/for i in 0..p.n {/for i in 1..p.n {/|an off-by-one in a discrepancy count: the box counts of the star discrepancy skip the first point"
  "reflection|crates/ldc-floor/src/billiard/walker.rs|0,/self.sx = -self.sx;/s//self.sy = -self.sy;/|a swapped reflection: a billiard hitting a vertical wall flips its y velocity"
)

want=("$@")
summary="$work/summary.txt"
{
  echo "# Mutation check of cargo xtask verify --quick"
  echo
  echo "Tree: $(git -C "$root" rev-parse --short HEAD). One fault per row; the claims that failed (a caught fault fails at least one)."
  echo
  echo "| mutant | fault | failed claims |"
  echo "|---|---|---|"
} >"$summary"
missed=0
for m in "${mutants[@]}"; do
  IFS='|' read -r name file expr what <<<"$m"
  if [ "${#want[@]}" -gt 0 ] && ! printf '%s\n' "${want[@]}" | grep -qx "$name"; then
    continue
  fi
  dir="$work/tree"
  rm -rf "$dir"
  mkdir -p "$dir"
  git -C "$root" archive HEAD | tar -x -C "$dir"
  for other in "${mutants[@]}"; do
    touch "$dir/$(cut -d'|' -f2 <<<"$other")"
  done
  before=$(md5sum "$dir/$file")
  sed -i "$expr" "$dir/$file"
  if [ "$before" = "$(md5sum "$dir/$file")" ]; then
    echo "mutant $name: the sed expression changed nothing in $file (the code moved?)" >&2
    exit 1
  fi
  echo "== mutant $name: $what"
  (cd "$dir" && cargo build --quiet --profile test -p xtask)
  log="$work/$name.log"
  status=0
  (cd "$dir" && "$CARGO_TARGET_DIR/debug/xtask" verify --quick --out "$work/$name-report") >"$log" 2>&1 || status=$?
  report="$work/$name-report/report.md"
  failed=""
  if [ -f "$report" ]; then
    # the first cell of every failed row
    failed=$(grep -F '**FAIL**' "$report" | sed 's/^| //; s/ | .*//' | paste -sd ';' - || true)
  fi
  if [ "$status" -ne 0 ] && [ -z "$failed" ]; then
    failed="verify aborted: $(tail -n 1 "$log")"
  fi
  if [ "$status" -eq 0 ]; then
    missed=$((missed + 1))
    failed="**none: not caught**"
  fi
  echo "   failed: $failed"
  echo "| $name | $what | ${failed//|/\\|} |" >>"$summary"
done
echo
echo "summary: $summary"
exit "$missed"
