# sh expected.sh > expout: the failure after 3 roll-outs, then the closed form
# of 0001 (eq. (14), alpha = 1, o(s) = s/2 + 1/4) for the resumed run.
printf '%s\n' "status 1" \
  "manifold-learn: environment 'sh env.sh 0.005 3': it exited with status 0 after 3 roll-outs (roll-out 4)" \
  "3" "no output" "status 0"
sh "$(dirname "$0")/../0001/expected.sh"
