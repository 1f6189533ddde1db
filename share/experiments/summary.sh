#!/bin/sh
# summary.md: the paper's claim for each simulation figure, our measured
# number and the command, from the rows the experiment scripts wrote
# (RESULTS/*.md). Usage: sh summary.sh RESULTS > summary.md
set -eu
r=$1
cat <<'EOF'
# The paper's figures, reproduced with dmptk

Nemec, Vuga and Ude, *Exploiting Previous Experience to Constrain Robot
Sensorimotor Learning*, section V. Made by `make -C share/experiments all`
(share/experiments/README.md); every number below is computed by the script
of the figure's target from the tables next to this file, and every random
number is seeded, so another run gives the same numbers. The plots are the
PNG files of the same names. The paper's "real robot" figures (8 and 10) are
simulated: the camera, the tracker and the robot's repeatability for the
throws, nothing for the cup (see Fig. 10). Not reproduced: Figs. 1, 7 and 9,
which show the set-up and photographs of the robot.

| figure | the paper | measured here | command |
|---|---|---|---|
EOF
for f in fig2 fig3 fig4 fig5 fig8 fig10 growth; do cat "$r/$f.md"; done
[ ! -e "$r/stage1.md" ] || cat "$r/stage1.md"  # stage 1, the paper's settings and ours
cat <<'EOF'

## Where we differ from the paper, and why

- **Fewer roll-outs than the paper on the manifold.** The first throw of
  stage 1 already lands near the target (median 0.073 m) and the landing is
  almost linear in the query (Fig. 3), so the manifold methods need few
  steps. Two fd rows: the paper's (eq. 10 with a fixed rate; the paper
  does not give its value, we name alpha = 0.01, and only an update can
  stop it) and ours, the default of `manifold-learn --method fd`, which
  takes a Newton step along its gradient estimate (manifold-learn(1)
  `--step newton`) and stops at any roll-out within 0.01 m, a gradient
  probe too, hence far fewer updates than the paper's "20".
- **Fig. 8 has milder noise than the real robot.** The simulated camera
  (5 mm, 5 % outliers) and repeatability (0.002 rad) are the settings of
  tests/pipeline/manifold-noise.sh, not a model of the paper's robot; with
  them 0.05 m is often met by the first throw, and 0.01 m can be learned as
  well (second Fig. 8 row), which the paper could not do on its robot.
- **Fig. 10 has no noise at all.** cup-sim has no noise, seed or
  repeatability option (it is deterministic), so four experiments from one
  start would be four copies of one. They differ by their start query
  instead (s0 = 0.2, 0.4, 0.6, 0.8), which is not the paper's experiment;
  its roll-out counts are not comparable with the paper's.
- **Figs. 5 and 6**: the search starts at the mean of the two
  demonstrations' queries, s = 0.5, whose swing is caught with the 0.37 m
  string by the construction of cup-sim's demonstration family
  (cup-sim(1)); so it is caught at the first roll-out there, and the
  paper's "2-3 roll-outs" is comparable only with the 0.35 m string.
- **Fig. 4**: the paper gives no number of roll-outs, only the curve; our
  task is an impact angle 2.9 degrees steeper than the stage-2 throw, to
  0.01 m and 1 degree (as bench/inclination.sh), with 34 parameters where
  the paper has 36 (one tau for all joints).
- **Database growth** is not a figure of the paper. A target that is not
  reached is counted in its row; its movement is added all the same, under
  the point where it landed, so that the database stays true.
- **Time**: nothing was cut to fit the time limit; every experiment runs at
  the paper's size (100 targets, 100 runs, 20 and 4 experiments).
EOF

# The dynamic world's block, when its tables are there (make dynamic, or all).
[ -e "$r/dynamic/fig2.md" ] || exit 0
cat <<'EOF2'

## The dynamic world

The same throwing experiments with `throw-sim --physics mujoco` as the
environment and `data/throw-db-dynamic` as the database (`make dynamic`;
tables and plots in `dynamic/`). The arm is the PA-10 of
`data/robots/pa10.urdf` simulated in MuJoCo: a 1 kHz computed-torque
controller (bandwidth 60 rad/s) with the URDF's torque limits, the ball held
by the hand until the release. The four demonstrations are the same planned
trajectories as in the kinematic world, but executed here they track with
an error (0.011-0.037 rad, torques saturated on up to a fifth of the
controller steps) and land a few millimetres from the targets they were
planned for, so the database tags each with where it lands in this world
(share/make-throw-db.sh --physics mujoco). The cup figures (5, 6, 10) run
in the 3-D MuJoCo cup (`cup-sim --physics mujoco`: a cup of capsules moved
by force-limited motors, the ball on a tendon) with its own two
demonstrations (`data/cup-db-dynamic`, a stroke-time family not built
around the catch, tagged with the miss each reaches; s is the fraction of
the way from the short one to the long one); it is as deterministic as the
2-D cup, so Fig. 10's experiments again differ only by their start.

| figure | the paper | measured in the dynamic world | command |
|---|---|---|---|
EOF2
for f in fig2 fig3 fig4 fig5 fig8 fig10 growth; do cat "$r/dynamic/$f.md"; done
[ ! -e "$r/dynamic/stage1.md" ] || cat "$r/dynamic/stage1.md"
