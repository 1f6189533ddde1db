#!/bin/sh
# Ball-in-a-cup from a single demonstration with PoWER alone (issue 6; the
# setting of Kober & Peters): each demonstration of data/cup-db (short, long)
# is fitted (ls, as measured in bench/README.md) with 15 basis functions per DOF (x, z: 30
# weights + 2 goals +
# tau = 33 parameters; the paper's 32 values per trajectory plus tau), then
# power-learn with its default exploration, the ball's closest approach to
# the cup (cup-sim(1)) as the error and a sharp reward (as Kober & Peters'
# exp(-alpha d^2)), until the ball is caught. (The signed miss is flat,
# -0.025, for swings whose ball never comes down through the rim's height:
# PoWER stalls there.) Prints the roll-outs to the first catch
# over SEEDS (default 100) seeds. Usage:
#   sh bench/cup-power.sh [BUILD_DIR]   (default build/release)
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build/release}
PATH=$build/bin:$PATH
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
seeds=${SEEDS:-100}
budget=${BUDGET:-1000}
printf '%-6s %6s %8s %8s %8s %8s %6s %9s\n' demo runs caught mean sd median max 'not caught'
for demo in 1:short 2:long; do
  id=${demo%%:*} name=${demo#*:}
  dmp-fit --method ls --basis 15 < "$root/data/cup-db/examples/$id.csv" > "$scratch/start.dmp"
  seed=1
  while [ "$seed" -le "$seeds" ]; do
    power-learn -q --target closest=0 --reward-scale 0.01 --success caught --env cup-sim --seed "$seed" --max-rollouts "$budget" \
      -o "$scratch/out.dmp" < "$scratch/start.dmp"
    sed -n 's/^# \(reached\|rollouts\)=//p' "$scratch/out.dmp" | tr '\n' ' '
    echo
    seed=$((seed + 1))
  done | awk -v d="$name" '{ n++; if ($1 == 1) { k = $2; c++; s += k; ss += k * k; v[c] = k; if (k > mx) mx = k } }
    END { for (a = 2; a <= c; a++) { t = v[a]; for (b = a - 1; b >= 1 && v[b] > t; b--) v[b + 1] = v[b]; v[b + 1] = t }
      med = c ? (c % 2 ? v[(c + 1) / 2] : (v[c / 2] + v[c / 2 + 1]) / 2) : 0; mu = c ? s / c : 0
      printf "%-6s %6d %8d %8.1f %8.1f %8.1f %6d %9d\n", d, n, c, mu, (c > 1 ? sqrt((ss - c * mu * mu) / (c - 1)) : 0), med, mx, n - c }'
done
