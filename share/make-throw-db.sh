#!/bin/sh
# Builds the throwing database: the paper's four demonstration throws
# (section V: targets q1..q4 = [2.0,0], [1.5,0.5], [3.5,0], [3.3,0.5]), each
# planned by throw-sim --plan for the shipped PA-10 and tagged with its target.
#   sh share/make-throw-db.sh DIR       (data/throw-db is made this way)
# The dmptk tools must be on PATH. This is also how to build a database of
# your own: dmp-db init, then one dmp-db add per example with its query.
set -eu
dir=${1:?usage: make-throw-db.sh DIR}
dmp-db init "$dir" --query x,y
for target in 2.0,0 1.5,0.5 3.5,0 3.3,0.5; do
  throw-sim --plan "$target" -q | dmp-db add "$dir" --query "$target" > /dev/null
done
dmp-db check -q "$dir"
