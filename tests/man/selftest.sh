#!/bin/sh
# selftest.sh TOOL MANDIR
#
# The man-page checks must be able to fail.  On copies of the pages in a
# temporary directory this checks that
#   - check-options.sh fails, naming the option, when the lines that mention
#     one of TOOL's long options are removed from TOOL's page;
#   - check-options.sh fails when TOOL has no page;
#   - lint.sh fails on a page with a mandoc error, and on a directory without
#     pages.
# Exits 0 if every check failed as it should, 1 otherwise.

me=man-selftest
LC_ALL=C
export LC_ALL
if [ $# -ne 2 ]; then
  echo "usage: selftest.sh TOOL MANDIR" >&2
  exit 2
fi
tool=$1
mandir=$2
name=${tool##*/}
here=$(cd "$(dirname "$0")" && pwd) || exit 1
page=$mandir/man1/$name.1
[ -f "$page" ] || { echo "$me: there is no manual page $page" >&2; exit 1; }

tmp=$(mktemp -d "${TMPDIR:-/tmp}/man-selftest.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT
trap 'exit 1' HUP INT TERM
status=0
wrong() {
  echo "$me: $*" >&2
  status=1
}

# The first long option of the help text other than --help and --version.
option=$("$tool" --help | tr -c 'A-Za-z0-9_-' '[\n*]' |
         awk '/^--[A-Za-z0-9]/ && $0 != "--help" && $0 != "--version" { print; exit }')
if [ -z "$option" ]; then
  wrong "found no long option in '$tool --help'"
else
  # Remove every source line that mentions the option, its hyphens written
  # as '-' or as '\-'.
  pattern=$(printf '%s\n' "$option" | sed 's/-/\\\\\\{0,1\\}-/g')
  mkdir -p "$tmp/cut/man1"
  grep -v -e "$pattern" "$page" >"$tmp/cut/man1/$name.1"
  if cmp -s "$page" "$tmp/cut/man1/$name.1"; then
    wrong "no line of $page mentions $option"
  else
    out=$(sh "$here/check-options.sh" "$tool" "$tmp/cut" 2>&1)
    rc=$?
    if [ "$rc" -eq 0 ]; then
      wrong "check-options.sh passed a copy of $name.1 without $option"
    else
      case " $out " in
        *" $option "*) echo "$me: ok: without $option: $out" ;;
        *) wrong "check-options.sh failed without naming $option: $out" ;;
      esac
    fi
  fi
fi

mkdir -p "$tmp/none/man1"
if out=$(sh "$here/check-options.sh" "$tool" "$tmp/none" 2>&1); then
  wrong "check-options.sh passed without a manual page"
else
  echo "$me: ok: without a page: $out"
fi

mkdir -p "$tmp/lint/man1"
cp "$page" "$tmp/lint/man1/$name.1"
printf '.ZZ an unknown macro\n' >>"$tmp/lint/man1/$name.1"
if out=$(sh "$here/lint.sh" "$tmp/lint" 2>&1); then
  wrong "lint.sh passed a page with an unknown macro"
else
  echo "$me: ok: a page with an error: $(printf '%s\n' "$out" | head -n 2 | tr '\n' ' ')"
fi

mkdir -p "$tmp/empty"
if out=$(sh "$here/lint.sh" "$tmp/empty" 2>&1); then
  wrong "lint.sh passed a directory without pages"
else
  echo "$me: ok: no pages: $out"
fi

exit "$status"
