#!/bin/sh
# share/demos/make-demos regenerates data/demos byte for byte.
set -eu
w=$(mktemp -d)
trap 'rm -rf "$w"' EXIT
"$1" "$w"
for f in "$DMPTK_SOURCE"/data/demos/*.csv; do
  cmp "$f" "$w/$(basename "$f")"
done
echo "$(ls "$w" | wc -l) demonstrations regenerated identically"
