# Sourced by the shell tests: wait for a condition, never for a fixed time.
# (POSIX sh; the helpers' own variables start with _w.)
#
#   wait_for SECONDS WHAT COMMAND [ARG...]
#       runs COMMAND every 0.05 s until it succeeds; returns 0 then. After
#       SECONDS of wall-clock time without success it prints
#       "wait_for: gave up after SECONDS s waiting for WHAT" on stderr and
#       returns 1. The bound only decides how soon a broken run fails: make it
#       generous (60 s in the pipeline tests, 30 s in a bad-input case), so
#       that no load can make a working run fail.
#   pid_gone PID
#       no process PID is running: none has that pid, or it is a zombie (dead,
#       waiting to be reaped by whichever parent it was given).
#
# Usage: . "$DMPTK_SOURCE/tests/support/wait.sh"
#        wait_for 60 "the environment to block (file blocked)" test -e blocked || exit 1

wait_for() {
  _wlimit=$1 _wwhat=$2
  shift 2
  _wend=$(($(date +%s) + _wlimit))
  until "$@"; do
    if [ "$(date +%s)" -ge "$_wend" ]; then
      echo "wait_for: gave up after $_wlimit s waiting for $_wwhat" >&2
      return 1
    fi
    sleep 0.05
  done
}

pid_gone() {
  # /proc/PID/stat: "PID (COMM) STATE ..."; COMM may hold spaces and parentheses.
  _wstat=$(cat "/proc/$1/stat" 2>/dev/null) || return 0
  [ -n "$_wstat" ] || return 0
  _wstate=${_wstat##*) }
  _wstate=${_wstate%% *}
  case $_wstate in
    Z | X) return 0 ;;
    *) return 1 ;;
  esac
}
