# Bash completion for the dmptk tools                      -*- shell-script -*-
#
# Source this file (. share/completion/dmptk.bash), or install it where
# bash-completion looks for completions, once under each tool's name.  It
# needs bash 4 or later, and nothing of the bash-completion package.
#
# It completes every option of each tool, long and short, as its --help lists
# them; the values of options with fixed choices (--method, --reward,
# --forcing-scale, --kernel, --loss, --plan of cup-sim, the groups of
# power-learn's --learn, the keys of --sigma and --ball); file names for FILE,
# REF, URDF and DIR arguments and for the tools' input FILE; command names for
# --env; and dmp-db's commands, its DIR, its add FILE and the ids of rm.
# Options may be written '--name VALUE' or '--name=VALUE', and abbreviated
# as getopt_long(3) allows.

# One option per line, "SHORT LONG ARG": SHORT the letter of the short option
# or - for none, LONG the long option without its dashes, and ARG what it
# takes:
#   -             no argument
#   value         a value with nothing to complete (a number, a name, a list)
#   file          a file name
#   dir           a directory name
#   urdf          a URDF file (names ending in .urdf, and directories)
#   cmd           a shell command (command names)
#   one:A,B       one of the words A, B, ...
#   list:A,B      a comma-separated list of the words A, B, ...
#   keys:A,B      a comma-separated list of KEY=VALUE with the keys A, B, ...
# The model options that dmp-fit, dmp-generalize and manifold-learn share:
_dmptk_model='
n basis value
- alpha-z value
- beta-z value
- alpha-x value
- width-scale value
- ridge value
- window value
- rest-tail value
'
# The options of the generalization, shared by dmp-generalize and
# manifold-learn:
_dmptk_generalization='
- kernel one:gaussian,tricube
- bandwidth value
- gp-prior value
- forcing-scale one:amplitude,none
'
# The options every tool has:
_dmptk_common='
q quiet -
h help -
V version -
'

_dmptk_opts_dmp_fit="
m method one:lwr,ls,ceres,traj
- rest-weight value
$_dmptk_model
- forcing-scale one:none,amplitude
- loss one:huber,cauchy,none
- loss-scale value
- max-iterations value
- report -
- report-against file
o output file
- binary -
$_dmptk_common"

_dmptk_opts_dmp_run="
d dt value
D duration value
t tau value
g goal value
s start value
- goal-quaternion value
- rotate-goal value
- velocity -
- acceleration -
o output file
- binary -
$_dmptk_common"

_dmptk_opts_dmp_db="
Q query value
o output file
$_dmptk_common"

_dmptk_opts_dmp_generalize="
d db dir
Q query value
k neighbours value
$_dmptk_generalization
$_dmptk_model
o output file
- binary -
$_dmptk_common"

_dmptk_opts_manifold_learn="
d db dir
t target value
- weights value
- reward one:exp,inverse
e env cmd
- env-timeout value
- env-restart value
j jobs value
- repeats value
m method one:secant,const,fd
- step one:newton,fixed,decaying
- stop-on-update -
- precision value
- tolerance value
- success value
- max-rollouts value
- stall value
- stall-fraction value
- rate value
- perturbation value
- start value
- log file
- resume file
- log-section value
- dt value
$_dmptk_generalization
$_dmptk_model
o output file
- binary -
$_dmptk_common"

_dmptk_opts_power_learn="
t target value
- weights value
- reward one:exp,inverse
- reward-scale value
e env cmd
- env-timeout value
- env-restart value
j jobs value
- repeats value
m method one:power,cmaes,model
l learn list:w,g,tau,release
- sigma keys:w,g,tau,release
- decay value
- adapt-variance -
- sigma-clip value
- best value
- batch value
- rollouts-per-update value
- population value
- directions value
- probe value
- radius value
- widen value
- broyden -
- shrink value
s seed value
- precision value
- tolerance value
- success value
- max-rollouts value
- log file
- resume file
- log-section value
- dt value
o output file
- binary -
$_dmptk_common"

_dmptk_opts_dmp_learn="
d db dir
t target value
- weights value
e env cmd
- precision value
- tolerance value
- query value
m method one:secant,const,fd
- stall value
- manifold-rollouts value
- power-rollouts value
- generalization value
- stage2 value
- stage3 value
- no-add -
- keep dir
- log file
- resume file
o output file
$_dmptk_common"

_dmptk_opts_throw_sim="
r robot urdf
- tip value
p posture value
R release value
- drag -
- ball keys:mass,diameter,cd,rho
- plane value
- repeatability value
- physics one:kinematic,mujoco
- control-rate value
- bandwidth value
- no-torque-limits -
- gripper-delay value
- gripper-jitter value
- camera value
- noise value
- dropout value
- outliers value
- seed value
- plan value
- joints value
- swing-time value
- release-pitch value
- elbow-ratio value
- yaw-swing value
- dt value
- render file
- frames value
- frame-size value
- view value
o output file
- binary -
$_dmptk_common"

_dmptk_opts_track_ball="
l loss one:huber,cauchy,none
s loss-scale value
- drag -
- ball keys:mass,diameter,cd,rho
- plane value
- min-observations value
o output file
$_dmptk_common"

_dmptk_opts_cup_sim="
L rope value
- restitution value
- step value
- trace file
- plan one:short,long
- render file
- frames value
- frame-size value
- view value
- stroke value
- physics one:kinematic,mujoco
- force-limit value
- bandwidth value
o output file
- binary -
$_dmptk_common"

# What the tools' words that are not options are: file (an input FILE),
# none (manifold-learn takes none), db (dmp-db's COMMAND DIR ...).
_dmptk_args_dmp_fit='file'
_dmptk_args_dmp_run='file'
_dmptk_args_dmp_db='db'
_dmptk_args_dmp_generalize='file'
_dmptk_args_manifold_learn='none'
_dmptk_args_power_learn='file'
_dmptk_args_dmp_learn='none'
_dmptk_args_throw_sim='file'
_dmptk_args_track_ball='file'
_dmptk_args_cup_sim='file'

# _dmptk_arg_kind OPT: the ARG of the option OPT of the current tool's table
# (_dmptk_table), OPT a short option -x, a long one --name or an unambiguous
# abbreviation --na of one; fails if OPT is none of them.
_dmptk_arg_kind() {
  local opt=$1 s l a match='' count=0
  while read -r s l a; do
    [[ -n $l ]] || continue
    if [[ $opt == --* ]]; then
      if [[ --$l == "$opt" ]]; then
        printf '%s\n' "$a"
        return 0
      elif [[ --$l == "$opt"* ]]; then
        match=$a
        count=$((count + 1))
      fi
    elif [[ $s != - && -$s == "$opt" ]]; then
      printf '%s\n' "$a"
      return 0
    fi
  done <<<"$_dmptk_table"
  [[ $count -eq 1 ]] || return 1
  printf '%s\n' "$match"
}

# _dmptk_needs_value WORD: succeeds, printing the ARG kind, if the option
# word WORD leaves its value to the next word: --name (or an abbreviation)
# of an option with an argument, or -x, or a cluster of short options -abx,
# whose last letter takes an argument and the others none.
_dmptk_needs_value() {
  local word=$1 kind i
  case $word in
    --) return 1 ;;
    --*=*) return 1 ;;
    --*)
      kind=$(_dmptk_arg_kind "$word") || return 1
      [[ $kind != - ]] || return 1
      printf '%s\n' "$kind"
      return 0 ;;
    -?*)
      for ((i = 1; i < ${#word}; i++)); do
        kind=$(_dmptk_arg_kind "-${word:i:1}") || return 1
        if [[ $kind != - ]]; then
          # The rest of the word, if any, is the value.
          [[ $((i + 1)) -eq ${#word} ]] || return 1
          printf '%s\n' "$kind"
          return 0
        fi
      done
      return 1 ;;
  esac
  return 1
}

# _dmptk_reply WORDS...: COMPREPLY from the candidates WORDS, each a whole
# replacement of the value being completed (_dmptk_value), trimmed to the part
# that readline completes: the text after the last COMP_WORDBREAKS character
# (such as = or :) of the word.
_dmptk_reply() {
  local text=${COMP_WORDS[COMP_CWORD]} rest w
  # A word of break characters alone (the = of --name=) leaves nothing.
  rest=$text
  while [[ -n $rest && $COMP_WORDBREAKS == *"${rest:0:1}"* ]]; do rest=${rest:1}; done
  [[ -n $rest ]] || text=
  local pre=${_dmptk_value%"$text"}
  [[ -z $_dmptk_quoted ]] || pre=
  COMPREPLY=()
  for w in "$@"; do
    [[ $w == "$_dmptk_value"* ]] || continue
    COMPREPLY+=("${w#"$pre"}")
  done
}

# _dmptk_lines: the lines of standard input as candidates (fed by a process
# substitution, not a pipe, so that COMPREPLY is set in this shell).
_dmptk_lines() {
  local -a lines=()
  mapfile -t lines
  _dmptk_reply "${lines[@]}"
}

# _dmptk_value_kind KIND: complete _dmptk_value as a value of kind KIND.
_dmptk_value_kind() {
  local kind=$1 cur words head item
  # After an opening quote readline completes what follows it.
  case $_dmptk_value in
    [\'\"]*) _dmptk_quoted=1 _dmptk_value=${_dmptk_value:1} ;;
  esac
  cur=$_dmptk_value
  case $kind in
    file)
      compopt -o filenames 2>/dev/null
      _dmptk_lines < <(compgen -f -- "$cur") ;;
    dir)
      compopt -o filenames 2>/dev/null
      _dmptk_lines < <(compgen -d -- "$cur") ;;
    urdf)
      compopt -o filenames 2>/dev/null
      _dmptk_lines < <(compgen -d -- "$cur"; compgen -f -X '!*.[uU][rR][dD][fF]' -- "$cur") ;;
    cmd)
      # The command's first word; nothing for its later words.
      case $cur in
        *[[:space:]\'\"]*) COMPREPLY=() ;;
        *) _dmptk_lines < <(compgen -c -- "$cur" | sort -u) ;;
      esac ;;
    one:*)
      words=${kind#one:}
      local -a choices=()
      IFS=, read -r -a choices <<<"$words"
      _dmptk_reply "${choices[@]}" ;;
    list:*)
      # Complete the last item of the comma-separated list.
      words=${kind#list:}
      head=
      [[ $cur == *,* ]] && head=${cur%,*},
      local -a all=()
      for item in ${words//,/ }; do all+=("$head$item"); done
      _dmptk_reply "${all[@]}" ;;
    keys:*)
      words=${kind#keys:}
      head=
      [[ $cur == *,* ]] && head=${cur%,*},
      local -a all=()
      if [[ ${cur##*,} == *=* ]]; then
        COMPREPLY=()
        return
      fi
      for item in ${words//,/ }; do all+=("$head$item="); done
      _dmptk_reply "${all[@]}"
      compopt -o nospace 2>/dev/null ;;
    *)
      COMPREPLY=() ;;
  esac
}

# _dmptk_options PREFIX: the options of the current tool that begin with
# PREFIX: the long ones for --..., all of them for - alone.
_dmptk_options() {
  local prefix=$1 s l a
  local -a all=()
  while read -r s l a; do
    [[ -n $l ]] || continue
    [[ $prefix == --* || $s == - ]] || all+=("-$s")
  done <<<"$_dmptk_table"
  while read -r s l a; do
    [[ -n $l ]] && all+=("--$l")
  done <<<"$_dmptk_table"
  _dmptk_value=$prefix
  _dmptk_reply "${all[@]}"
}

# The completion function of all the tools; $1 is the command as typed.
_dmptk() {
  local tool=${1##*/}
  local table_var=_dmptk_opts_${tool//-/_} args_var=_dmptk_args_${tool//-/_}
  local _dmptk_table=${!table_var} args=${!args_var} _dmptk_value _dmptk_quoted=
  [[ -n $_dmptk_table ]] || return 1
  COMPREPLY=()

  # The words as the tool sees them: COMP_WORDS split at COMP_WORDBREAKS
  # characters such as = and :, which are joined again here wherever the
  # line has no blank between two of them.
  local -a words=()
  local cword=0 i line=$COMP_LINE word
  for ((i = 0; i < ${#COMP_WORDS[@]}; i++)); do
    word=${COMP_WORDS[i]}
    if [[ $i -eq 0 || $line == [[:space:]]* ]]; then
      line=${line#"${line%%[![:space:]]*}"}
      words+=("$word")
    else
      words[${#words[@]} - 1]+=$word
    fi
    line=${line#"$word"}
    [[ $i -eq $COMP_CWORD ]] && cword=$((${#words[@]} - 1))
  done
  # When the cursor follows a blank, the word being completed is empty.
  if [[ $COMP_CWORD -ge ${#COMP_WORDS[@]} ]]; then
    words+=("")
    cword=$((${#words[@]} - 1))
  fi
  local cur=${words[cword]} kind

  # The words before the current one: which are values of options, which
  # are arguments, and whether an '--' ended the options.
  local -a positional=()
  local ended='' expect=''
  for ((i = 1; i < cword; i++)); do
    word=${words[i]}
    if [[ -n $expect ]]; then
      expect=
    elif [[ -n $ended || $word != -?* ]]; then
      positional+=("$word")
    elif [[ $word == -- ]]; then
      ended=1
    elif _dmptk_needs_value "$word" >/dev/null; then
      expect=1
    fi
  done

  if [[ -n $expect ]]; then
    # The value of the option before it.
    kind=$(_dmptk_needs_value "${words[cword - 1]}")
    _dmptk_value=$cur
    _dmptk_value_kind "$kind"
    return 0
  fi
  if [[ -z $ended && $cur == --*=* ]]; then
    # --name=VALUE
    kind=$(_dmptk_arg_kind "${cur%%=*}") || return 0
    _dmptk_value=${cur#*=}
    _dmptk_value_kind "$kind"
    return 0
  fi
  if [[ -z $ended && $cur == -* ]]; then
    _dmptk_options "$cur"
    return 0
  fi

  _dmptk_value=$cur
  case $args in
    file)
      _dmptk_value_kind file ;;
    db)
      # dmp-db COMMAND DIR [FILE | ID...]
      case ${#positional[@]} in
        0) _dmptk_value_kind one:init,add,list,check,rm ;;
        1) _dmptk_value_kind dir ;;
        *)
          case ${positional[0]} in
            add)
              [[ ${#positional[@]} -eq 2 ]] && _dmptk_value_kind file ;;
            rm)
              local index=${positional[1]}/index.csv
              index=${index/#\~/$HOME}
              [[ -r $index ]] &&
                _dmptk_lines < <(awk -F, '/^#/ || !n++ { next } /^[0-9]/ { print $1 }' "$index") ;;
          esac ;;
      esac ;;
  esac
  return 0
}

complete -F _dmptk dmp-fit
complete -F _dmptk dmp-run
complete -F _dmptk dmp-db
complete -F _dmptk dmp-generalize
complete -F _dmptk manifold-learn
complete -F _dmptk power-learn
complete -F _dmptk dmp-learn
complete -F _dmptk throw-sim
complete -F _dmptk track-ball
complete -F _dmptk cup-sim
