#!/bin/bash
# completion.sh [COMPLETION_FILE [TOOL...]]
#
# Checks the bash completion share/completion/dmptk.bash (or COMPLETION_FILE)
# in bash, for each TOOL (by default the nine dmptk tools, found on PATH):
#   - the file has exactly one 'complete -F FUNCTION TOOL' line, and sourcing
#     it registers that completion;
#   - completing 'TOOL --' offers exactly the long options that 'TOOL --help'
#     lists, each once, and 'TOOL -' exactly its short and long options;
#   - the completion's option table gives an argument to exactly the options
#     that --help shows with one (such as '--method M'), and the fixed choices
#     it offers for an option are all named in that option's help;
# and then a set of value completions: fixed choices (--method, --reward,
# --forcing-scale, --kernel, --loss, --plan, --learn, --sigma, --ball, in
# '--name VALUE', '--name=VALUE', abbreviated and short forms), file and
# directory names, dmp-db's commands and ids, and command names for --env.
# The completion function is called as bash calls it, with COMP_WORDS split
# at the default COMP_WORDBREAKS.  Exits 0 if every check passes, 1 naming
# the failures otherwise.

[ -n "${BASH_VERSION:-}" ] || exec bash "$0" "$@"
set -u
me=completion
LC_ALL=C
export LC_ALL
here=$(cd "$(dirname "$0")" && pwd) || exit 1
file=${1:-${DMPTK_SOURCE:-$here/../..}/share/completion/dmptk.bash}
[ $# -gt 0 ] && shift
if [ $# -gt 0 ]; then
  tools=("$@")
else
  tools=(dmp-fit dmp-run dmp-db dmp-generalize manifold-learn power-learn throw-sim track-ball cup-sim)
fi
[ -r "$file" ] || { echo "$me: cannot read $file" >&2; exit 1; }

tmp=$(mktemp -d "${TMPDIR:-/tmp}/completion.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT
trap 'exit 1' HUP INT TERM

# Source the file as an interactive shell would, with the default word breaks.
COMP_WORDBREAKS=$' \t\n"\'@><=;|&(:'
# shellcheck source=/dev/null
. "$file" || { echo "$me: sourcing $file failed" >&2; exit 1; }

failures=0
checks=0
fail() {
  echo "$me: FAIL: $*" >&2
  failures=$((failures + 1))
}
pass() {
  checks=$((checks + 1))
}

# complete_line LINE: call the completion function of LINE's first word as
# bash does when TAB is pressed at the end of LINE; the candidates are left
# in COMPREPLY, and also printed sorted, one per line, in $tmp/reply.  LINE
# is split at blanks (no quoting) and each piece at runs of COMP_WORDBREAKS
# characters, which become words of their own; a LINE that ends in a blank
# has an empty last word.
complete_line() {
  local line=$1 piece word c i
  local -a pieces
  COMP_WORDS=()
  read -r -a pieces <<<"$line"
  for piece in "${pieces[@]}"; do
    word=
    for ((i = 0; i < ${#piece}; i++)); do
      c=${piece:i:1}
      if [[ $COMP_WORDBREAKS == *"$c"* ]]; then
        if [[ -n $word && $COMP_WORDBREAKS != *"${word: -1}"* ]]; then
          COMP_WORDS+=("$word")
          word=
        fi
      elif [[ -n $word && $COMP_WORDBREAKS == *"${word: -1}"* ]]; then
        COMP_WORDS+=("$word")
        word=
      fi
      word+=$c
    done
    COMP_WORDS+=("$word")
  done
  [[ $line == *[[:space:]] ]] && COMP_WORDS+=("")
  COMP_CWORD=$((${#COMP_WORDS[@]} - 1))
  COMP_LINE=$line
  COMP_POINT=${#line}
  local spec func
  spec=$(complete -p "${COMP_WORDS[0]}" 2>/dev/null) || { COMPREPLY=(); : >"$tmp/reply"; return 1; }
  func=$(printf '%s\n' "$spec" | sed -n 's/.* -F \([^ ]*\) .*/\1/p')
  COMPREPLY=()
  "$func" "${COMP_WORDS[0]}" "${COMP_WORDS[COMP_CWORD]}" "${COMP_WORDS[COMP_CWORD - 1]}"
  if [ ${#COMPREPLY[@]} -eq 0 ]; then
    : >"$tmp/reply"
  else
    printf '%s\n' "${COMPREPLY[@]}" | sort >"$tmp/reply"
  fi
}

# expect LINE WORD...: completing LINE offers exactly the WORDs (any order).
expect() {
  local line=$1
  shift
  complete_line "$line"
  if [ $# -eq 0 ]; then
    : >"$tmp/want"
  else
    printf '%s\n' "$@" | sort >"$tmp/want"
  fi
  if cmp -s "$tmp/want" "$tmp/reply"; then
    pass
  else
    fail "'$line<TAB>' offers [$(tr '\n' ' ' <"$tmp/reply")], expected [$(tr '\n' ' ' <"$tmp/want")]"
  fi
}

# expect_some LINE WORD...: completing LINE offers at least the WORDs.
expect_some() {
  local line=$1 w
  shift
  complete_line "$line"
  for w in "$@"; do
    if grep -F -x -q -e "$w" "$tmp/reply"; then
      pass
    else
      fail "'$line<TAB>' does not offer '$w' (it offers [$(tr '\n' ' ' <"$tmp/reply" | cut -c1-200)])"
    fi
  done
}

# 1. Options, for every tool, against its --help.
for tool in "${tools[@]}"; do
  name=${tool##*/}
  if ! command -v "$tool" >/dev/null 2>&1; then
    fail "$name: '$tool' is not an executable command (is the build's bin/ on PATH?)"
    continue
  fi
  if ! "$tool" --help >"$tmp/help" 2>"$tmp/help.err"; then
    fail "$name: '$tool --help' failed: $(head -n 1 "$tmp/help.err")"
    continue
  fi

  specs=$(complete -p "$name" 2>/dev/null | grep -c -e ' -F ')
  if [ "$specs" -eq 1 ]; then pass; else fail "$name: $specs 'complete -F' specifications, expected 1"; fi
  lines=$(grep -c -E "^[[:space:]]*complete[[:space:]].*-F[[:space:]]+[^[:space:]]+[[:space:]]+${name}[[:space:]]*\$" "$file")
  if [ "$lines" -eq 1 ]; then pass; else fail "$name: $file has $lines 'complete -F ... $name' lines, expected 1"; fi

  # The option definitions of the help: lines '  -x, --name ...' or
  # '      --name ...'; an option with an argument has its placeholder after
  # one blank ('--method M'), one without is followed by two or more.
  sed -n 's/^ \{1,\}\(-[A-Za-z], \)\{0,1\}\(--[A-Za-z0-9][A-Za-z0-9-]*\)\(.*\)$/\2\3/p' "$tmp/help" >"$tmp/defs"
  sed 's/ .*//' "$tmp/defs" | sort -u >"$tmp/longs"
  grep -o -e '^ \{1,\}-[A-Za-z],' "$tmp/help" | tr -d ' ,' | sort -u >"$tmp/shorts"
  if [ ! -s "$tmp/longs" ]; then
    fail "$name: found no long options in '$tool --help'"
    continue
  fi

  # Every option that the help text mentions anywhere is one it defines.
  tr -c 'A-Za-z0-9_-' '[\n*]' <"$tmp/help" | grep -e '^--[A-Za-z0-9]' | sort -u >"$tmp/mentioned"
  extra=$(comm -13 "$tmp/longs" "$tmp/mentioned" | tr '\n' ' ')
  if [ -z "$extra" ]; then pass; else fail "$name: --help mentions options it does not list: $extra"; fi

  complete_line "$name --"
  dups=$(uniq -d "$tmp/reply" | tr '\n' ' ')
  if [ -z "$dups" ]; then pass; else fail "$name: '$name --' offers more than once: $dups"; fi
  if cmp -s "$tmp/longs" "$tmp/reply"; then
    pass
  else
    fail "$name: '$name --' offers other options than --help lists: missing [$(comm -23 "$tmp/longs" "$tmp/reply" | tr '\n' ' ')], extra [$(comm -13 "$tmp/longs" "$tmp/reply" | tr '\n' ' ')]"
  fi

  complete_line "$name -"
  sort -u "$tmp/longs" "$tmp/shorts" >"$tmp/all"
  if cmp -s "$tmp/all" "$tmp/reply"; then
    pass
  else
    fail "$name: '$name -' offers other options than --help lists: missing [$(comm -23 "$tmp/all" "$tmp/reply" | tr '\n' ' ')], extra [$(comm -13 "$tmp/all" "$tmp/reply" | tr '\n' ' ')]"
  fi

  # Arguments and choices, from the completion's own option table.
  table_var=_dmptk_opts_${name//-/_}
  _dmptk_table=${!table_var:-}
  while IFS= read -r def; do
    option=${def%% *}
    case ${def#"$option"} in
      ' '[!\ ]*) help_arg=1 ;;
      *) help_arg=0 ;;
    esac
    if ! kind=$(_dmptk_arg_kind "$option"); then
      fail "$name: the completion's table has no $option"
      continue
    fi
    if [ "$kind" = - ]; then comp_arg=0; else comp_arg=1; fi
    if [ "$help_arg" = "$comp_arg" ]; then
      pass
    else
      fail "$name: $option takes $([ "$help_arg" = 1 ] && echo an || echo no) argument in --help, $([ "$comp_arg" = 1 ] && echo an || echo no) argument in the completion"
    fi
    case $kind in
      one:* | list:*)
        # The option's help: its definition line and the indented lines after it.
        awk -v opt="$option" '
          found && match($0, /[^ ]/) > 20 { print; next }
          found { exit }
          /^ +(-[A-Za-z], )?--/ { o = ($1 ~ /^--/) ? $1 : $2; if (o == opt) { found = 1; print } }' \
          "$tmp/help" | tr -c 'A-Za-z0-9_-' '[\n*]' | grep -v '^$' | sort -u >"$tmp/opthelp"
        for choice in $(printf '%s\n' "${kind#*:}" | tr ',' ' '); do
          if grep -F -x -q -e "$choice" "$tmp/opthelp"; then
            pass
          else
            fail "$name: the completion offers '$choice' for $option, which its --help does not name"
          fi
        done ;;
    esac
  done <"$tmp/defs"
  while read -r letter; do
    if _dmptk_arg_kind "$letter" >/dev/null; then pass; else fail "$name: the completion's table has no $letter"; fi
  done <"$tmp/shorts"
done

# 2. Values.  In a scratch directory with known files.
mkdir "$tmp/work" && cd "$tmp/work" || exit 1
mkdir -p db/examples sub
printf '# kind=db-index\n# query=x,y\n# revision=3\n# next_id=8\nid,x,y\n2,2,0\n5,1.5,0.5\n7,3.5,0\n' >db/index.csv
: >demo.csv
: >arm.urdf
: >notes.txt

# fixed choices
expect 'dmp-fit --method ' lwr ls ceres traj
expect 'dmp-fit --method l' lwr ls
expect 'dmp-fit --method=' lwr ls ceres traj
expect 'dmp-fit --method=c' ceres
expect 'dmp-fit --meth ' lwr ls ceres traj
expect 'dmp-fit -m ' lwr ls ceres traj
expect 'dmp-fit -qm ' lwr ls ceres traj
expect 'dmp-fit --forcing-scale ' none amplitude
expect 'dmp-fit --loss ' huber cauchy none
expect 'dmp-fit --loss-scale ' # a number
expect 'dmp-generalize --kernel ' gaussian tricube
expect 'dmp-generalize --forcing-scale=a' amplitude
expect 'manifold-learn --method ' secant const fd
expect 'manifold-learn --reward ' exp inverse
expect 'manifold-learn --kernel t' tricube
expect 'power-learn --method ' power cmaes model
expect 'power-learn -m c' cmaes
expect 'power-learn --reward=' exp inverse
expect 'power-learn --learn w,t' w,tau
expect 'power-learn --learn ' w g tau release
expect 'power-learn --sigma w=0.05,ta' 0.05,tau=
expect 'power-learn --sigma r' release=
expect 'power-learn --sigma=w=0.1,g' 0.1,g=
expect 'throw-sim --ball d' diameter=
expect 'track-ball --loss ' huber cauchy none
expect 'track-ball -l h' huber
expect 'cup-sim --plan ' short long
expect 'cup-sim --plan=l' long
expect 'dmp-run --dt ' # a number
# dmp-db: commands, DIR, FILE, ids
expect 'dmp-db ' init add list check rm
expect 'dmp-db c' check
expect 'dmp-db -q c' check
expect 'dmp-db list ' db sub
expect 'dmp-db -o out.csv list d' db
expect 'dmp-db rm db ' 2 5 7
expect 'dmp-db --query x,y init ' db sub
expect 'dmp-db rm db 2 ' 2 5 7
expect_some 'dmp-db add db --query 2,0 ' demo.csv notes.txt
expect 'dmp-db add db --query 2,0 demo.csv ' # one FILE only
# file and directory names (directories without their slash, which the
# shell adds because of compopt -o filenames)
expect_some 'dmp-fit ' demo.csv sub
expect_some 'dmp-fit --basis 10 --method=ls -q ' demo.csv sub
expect 'dmp-fit d' demo.csv db
expect 'dmp-fit --output d' demo.csv db
expect 'dmp-fit --report-against=de' demo.csv
expect 'dmp-fit -qo de' demo.csv
expect 'dmp-fit -- d' demo.csv db
expect 'dmp-generalize --db ' db sub
expect 'dmp-generalize -d s' sub
expect 'manifold-learn --log d' demo.csv db
expect 'manifold-learn ' # no FILE argument
expect 'throw-sim --robot ' arm.urdf db sub
expect 'throw-sim -r a' arm.urdf
expect 'cup-sim --trace n' notes.txt
expect "dmp-fit 'de" demo.csv
expect "dmp-fit --method 'l" lwr ls
# command names for --env
expect_some 'manifold-learn --env throw-s' throw-sim
expect_some 'power-learn -e cup-' cup-sim
expect_some "manifold-learn --env 'throw-s" throw-sim
expect "manifold-learn --env 'throw-sim --cam" # not the command's own options

if [ "$failures" -eq 0 ]; then
  echo "$me: all $checks checks passed (${#tools[@]} tools)"
  exit 0
fi
echo "$me: $failures of $((checks + failures)) checks failed" >&2
exit 1
