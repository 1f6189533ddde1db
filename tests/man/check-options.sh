#!/bin/sh
# check-options.sh TOOL MANDIR
#
# Every option that 'TOOL --help' prints, long (--name) and short (-x), must
# appear in the tool's manual page MANDIR/man1/NAME.1 as mandoc renders it
# (NAME is TOOL without its directory).  Exits 0 if all are there, 1 with a
# message naming the missing options (or whatever else went wrong) if not.
#
# Options are found by cutting text into tokens of the characters
# [A-Za-z0-9_-]; a token '--x...' is a long option, a token '-x' with x a
# letter a short one.  Both the help text and the rendered page are cut the
# same way, so '--loss' is not satisfied by '--loss-scale', nor '-n' by '-n5'.

me=check-options
LC_ALL=C
export LC_ALL
if [ $# -ne 2 ]; then
  echo "usage: $me TOOL MANDIR" >&2
  exit 2
fi
tool=$1
mandir=$2
name=${tool##*/}
page=$mandir/man1/$name.1

fail() {
  echo "$me: $name: $*" >&2
  exit 1
}

[ -f "$page" ] || fail "there is no manual page $page"
command -v mandoc >/dev/null 2>&1 || fail "mandoc is not installed (it renders the page)"
command -v "$tool" >/dev/null 2>&1 || fail "'$tool' is not an executable command (is the build's bin/ on PATH?)"

tmp=$(mktemp -d "${TMPDIR:-/tmp}/check-options.XXXXXX") || fail "cannot create a temporary directory"
trap 'rm -rf "$tmp"' EXIT
trap 'exit 1' HUP INT TERM

"$tool" --help >"$tmp/help" 2>"$tmp/help.err"
rc=$?
[ "$rc" -eq 0 ] || fail "'$tool --help' exited with status $rc: $(head -n 1 "$tmp/help.err")"
[ -s "$tmp/help" ] || fail "'$tool --help' printed nothing on standard output"

# Tokens of [A-Za-z0-9_-], one per line.
tokens() {
  tr -c 'A-Za-z0-9_-' '[\n*]' | grep -v '^$'
}

# Options in the help text, sorted, once each.
tokens <"$tmp/help" | awk '/^--[A-Za-z0-9]/ || /^-[A-Za-z]$/' | sort -u >"$tmp/options"
count=$(wc -l <"$tmp/options")
[ "$count" -gt 0 ] || fail "found no options in the output of '$tool --help'"

# The page as plain text: render wide so that little is wrapped, remove the
# backspace overstrikes of bold (c BS c) and underlining (_ BS c), and undo
# line breaks that mandoc made after a hyphen inside a word (a page that
# writes '--max-iterations' without escaping its hyphens may be broken there).
mandoc -Tascii -O width=400 "$page" >"$tmp/rendered" 2>"$tmp/mandoc.err"
[ -s "$tmp/rendered" ] || fail "mandoc rendered nothing from $page: $(head -n 1 "$tmp/mandoc.err")"
bs=$(printf '\b')
sed "s/.$bs//g" "$tmp/rendered" |
  awk '{
         if (held != "") { sub(/^[ \t]+/, ""); $0 = held $0; held = "" }
         if ($0 ~ /[A-Za-z0-9]-$/) { held = $0; next }
         print
       }
       END { if (held != "") print held }' >"$tmp/page.txt"
tokens <"$tmp/page.txt" | sort -u >"$tmp/page.tokens"

missing=
while IFS= read -r option; do
  grep -F -x -q -e "$option" "$tmp/page.tokens" || missing="$missing $option"
done <"$tmp/options"

if [ -n "$missing" ]; then
  echo "$me: $name: options of '$name --help' missing from $page:$missing" >&2
  exit 1
fi
echo "$me: $name: all $count options of '$name --help' are in $page"
exit 0
