#!/bin/sh
# throw-sim --render and cup-sim --render as a user runs them: the outcome rows
# are those of a run without --render, the PNG's signature and IHDR size are
# those of the strip (frames side by side in a 2-pixel border), the same run
# gives the same bytes, for both physics of the throw and of the cup. (The
# pixels are checked in tests/unit/render_test.cpp and png_test.cpp, decoded
# by libpng.) Skipped, exit 77, only when no OpenGL context can be made.
set -eu
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
cd "$scratch"
fail=0

# The PNG's first 24 bytes: signature (8), IHDR's length and type (8), width, height.
header() { od -An -tu1 -N24 "$1" | tr -s ' \n' ' ' | sed 's/^ //; s/ $//'; }
check_png() {  # FILE WIDTH HEIGHT
  header "$1" | awk -v f="$1" -v w="$2" -v h="$3" '{
    if ($1 " " $2 " " $3 " " $4 " " $5 " " $6 " " $7 " " $8 != "137 80 78 71 13 10 26 10") {
      print "FAIL: " f ": no PNG signature"; exit 1 }
    if ($9 " " $10 " " $11 " " $12 " " $13 " " $14 " " $15 " " $16 != "0 0 0 13 73 72 68 82") {
      print "FAIL: " f ": IHDR is not the first chunk"; exit 1 }
    W = (($17 * 256 + $18) * 256 + $19) * 256 + $20; H = (($21 * 256 + $22) * 256 + $23) * 256 + $24
    if (W != w || H != h) { print "FAIL: " f " is " W " x " H ", not " w " x " h; exit 1 } }' ||
    fail=1
}

throw-sim --plan 2.5,0.2 -q > throw.csv
throw-sim throw.csv > plain.out
if ! throw-sim --render a.png --frames 3 --frame-size 64x48 throw.csv > a.out 2> err; then
  cat err
  if grep -q 'no OpenGL context' err; then echo "SKIP: no OpenGL context"; exit 77; fi
  exit 1
fi
cmp plain.out a.out || { echo "FAIL: --render changed the outcome rows"; fail=1; }
throw-sim --render b.png --frames 3 --frame-size 64x48 throw.csv > /dev/null
cmp a.png b.png || { echo "FAIL: the same throw drawn twice differs"; fail=1; }
check_png a.png $((2 + 3 * 66)) $((2 + 50))

throw-sim --physics mujoco throw.csv > plain.out
throw-sim --physics mujoco --render m.png --frames 2 --frame-size 40x30 --view 90,-10 throw.csv \
  > m.out
cmp plain.out m.out || { echo "FAIL: --render changed the dynamic outcome rows"; fail=1; }
check_png m.png $((2 + 2 * 42)) $((2 + 32))
cmp -s m.png a.png && { echo "FAIL: two different pictures are the same"; fail=1; }

# Two roll-outs: two rows.
cat throw.csv > two.csv
echo >> two.csv
throw-sim --plan 1.5,0 -q >> two.csv
throw-sim --render two.png --frames 4 --frame-size 32x24 two.csv > /dev/null
check_png two.png $((2 + 4 * 34)) $((2 + 2 * 26))

cup-sim --plan short | cup-sim --render c.png --frames 5 --frame-size 24x32 > c.out
cup-sim --plan short | cup-sim > plain.out
cmp plain.out c.out || { echo "FAIL: --render changed the cup's outcome rows"; fail=1; }
check_png c.png $((2 + 5 * 26)) $((2 + 34))

# The 3-D MuJoCo cup: both demonstrations, two rows; the same rows as without
# --render, the same bytes twice, not the 2-D cup's picture.
{ cup-sim --physics mujoco --plan short; cup-sim --physics mujoco --plan long; } > swings.csv
cup-sim --physics mujoco swings.csv > plain.out
cup-sim --physics mujoco --render d.png --frames 3 --frame-size 24x32 swings.csv > d.out
cmp plain.out d.out || { echo "FAIL: --render changed the 3-D cup's outcome rows"; fail=1; }
cup-sim --physics mujoco --render e.png --frames 3 --frame-size 24x32 swings.csv > /dev/null
cmp d.png e.png || { echo "FAIL: the same 3-D cup drawn twice differs"; fail=1; }
check_png d.png $((2 + 3 * 26)) $((2 + 2 * 34))
cup-sim --plan short | cup-sim --render c3.png --frames 3 --frame-size 24x32 > /dev/null
cup-sim --physics mujoco --plan short | cup-sim --physics mujoco --render d3.png --frames 3 \
  --frame-size 24x32 > /dev/null
cmp -s c3.png d3.png && { echo "FAIL: the 2-D and the 3-D cup give the same picture"; fail=1; }
[ $fail = 0 ] && echo "render: ok"
exit $fail
