# Sourced by the pipeline tests: work in a scratch directory (removed on exit)
# holding a copy of a shipped database as ./db, without its cache, so that a
# test never writes into the source tree. Also brings wait_for and pid_gone
# (tests/support/wait.sh): wait for a condition, never a fixed time.
# Usage: . "$DMPTK_SOURCE/tests/pipeline/lib.sh"; scratch_with_db throw-db
. "$DMPTK_SOURCE/tests/support/wait.sh"
scratch_with_db() {
  scratch=$(mktemp -d)
  trap 'rm -rf "$scratch"' EXIT
  cd "$scratch"
  cp -r "$DMPTK_SOURCE/data/$1" db
  rm -rf db/cache
}
