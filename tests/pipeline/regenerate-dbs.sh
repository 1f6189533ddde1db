#!/bin/sh
# share/make-throw-db.sh and share/make-cup-db.sh regenerate data/throw-db and
# data/cup-db: the same index, and examples equal to a relative 1e-9.
set -eu
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
for name in throw cup; do
  sh "$DMPTK_SOURCE/share/make-$name-db.sh" "$scratch/$name-db"
  cmp "$DMPTK_SOURCE/data/$name-db/index.csv" "$scratch/$name-db/index.csv"
  for f in "$DMPTK_SOURCE/data/$name-db/examples/"*.csv; do
    table-diff "$f" "$scratch/$name-db/examples/$(basename "$f")" --rel 1e-9 --abs 1e-12
  done
done
echo "databases regenerated"
