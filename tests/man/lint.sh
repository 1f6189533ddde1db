#!/bin/sh
# lint.sh MANDIR
#
# 'mandoc -Tlint -Wwarning' on every manual page under MANDIR (files named
# *.1 to *.9, found when the test runs, so new pages are checked too) must
# print nothing and exit 0.  Exits 1, showing mandoc's messages, if any page
# fails, or if there is no page at all.

me=man-lint
LC_ALL=C
export LC_ALL
if [ $# -ne 1 ]; then
  echo "usage: lint.sh MANDIR" >&2
  exit 2
fi
mandir=$1
[ -d "$mandir" ] || { echo "$me: $mandir is not a directory" >&2; exit 1; }
command -v mandoc >/dev/null 2>&1 || { echo "$me: mandoc is not installed" >&2; exit 1; }

tmp=$(mktemp "${TMPDIR:-/tmp}/man-lint.XXXXXX") || exit 1
trap 'rm -f "$tmp"' EXIT
trap 'exit 1' HUP INT TERM

pages=0
bad=0
# Page names contain no newlines; read them one per line.
find "$mandir" -type f -name '*.[1-9]' | sort >"$tmp"
while IFS= read -r page; do
  pages=$((pages + 1))
  out=$(mandoc -Tlint -Wwarning "$page" 2>&1)
  rc=$?
  if [ "$rc" -ne 0 ] || [ -n "$out" ]; then
    bad=$((bad + 1))
    echo "$me: $page: mandoc -Tlint -Wwarning exited with status $rc:" >&2
    [ -z "$out" ] || printf '%s\n' "$out" >&2
  fi
done <"$tmp"

if [ "$pages" -eq 0 ]; then
  echo "$me: no manual pages (*.1 to *.9) under $mandir" >&2
  exit 1
fi
if [ "$bad" -ne 0 ]; then
  echo "$me: $bad of $pages pages are not lint clean" >&2
  exit 1
fi
echo "$me: $pages pages lint clean"
exit 0
