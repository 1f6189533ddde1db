#!/bin/sh
# Builds the ball-in-a-cup database: the two demonstration swings of the
# paper's Fig. 5a/5b (cup-sim --plan short|long), tagged with a 1-D query:
# 0 = the swing that falls short, 1 = the one that goes long.
#   sh share/make-cup-db.sh DIR         (data/cup-db is made this way)
set -eu
dir=${1:?usage: make-cup-db.sh DIR}
dmp-db init "$dir" --query s
cup-sim --plan short | dmp-db add "$dir" --query 0 > /dev/null
cup-sim --plan long | dmp-db add "$dir" --query 1 > /dev/null
dmp-db check -q "$dir"
