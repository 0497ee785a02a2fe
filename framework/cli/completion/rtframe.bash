# rtframe.bash - bash completion for rtframe (installed by meson under
# share/bash-completion/completions/rtframe; or: source this file).
#
# Completes the subcommands and each one's options from the program's own help
# texts (`rtframe --help`, `rtframe COMMAND --help`), so the lists cannot drift from
# the tool; file names for operands and FILE/DIR options; and, after --set, the
# task-set keys: the top-level ones and tasks.NAME.FIELD for the task names found in
# the YAML file already on the command line.

_rtframe_cmds() {
	"$1" --help 2>/dev/null | awk '/^Commands:/ { on = 1; next } on && /^  [a-z]/ { print $1 } on && /^$/ { exit }'
}

_rtframe_opts() {
	# the options named in the SYNOPSIS and OPTIONS sections (not the examples)
	"$1" "$2" --help 2>/dev/null |
		awk '/^[A-Z]/ { on = ($1 == "SYNOPSIS" || $1 == "OPTIONS") } on' |
		grep -oE -- '--[a-z][a-z0-9-]*' | sort -u
}

_rtframe_set_keys() {
	local file=$1
	printf '%s\n' name= duration= scheduler= cpus= partition=
	[ -r "$file" ] || return
	local t
	for t in $(awk '/^[[:space:]]*-[[:space:]]*name:/ { print $NF }' "$file"); do
		printf 'tasks.%s.%s\n' "$t" kind= "$t" period= "$t" deadline= "$t" wcet= "$t" \
			offset= "$t" cpu= "$t" priority= "$t" on_overrun= "$t" bcet= "$t" jitter= \
			"$t" release_lead=
	done
}

_rtframe() {
	local cur prev prog cmd i yaml=""
	cur=${COMP_WORDS[COMP_CWORD]}
	prev=${COMP_WORDS[COMP_CWORD-1]}
	prog=${COMP_WORDS[0]}
	if [ "$COMP_CWORD" -eq 1 ]; then
		COMPREPLY=($(compgen -W "$(_rtframe_cmds "$prog") --help --version" -- "$cur"))
		return
	fi
	cmd=${COMP_WORDS[1]}
	for ((i = 2; i < COMP_CWORD; i++)); do
		case ${COMP_WORDS[i]} in *.yaml|*.yml) yaml=${COMP_WORDS[i]} ;; esac
	done
	case $prev in
	--set)
		compopt -o nospace 2>/dev/null
		COMPREPLY=($(compgen -W "$(_rtframe_set_keys "$yaml")" -- "$cur"))
		return ;;
	--out|--plot|--csv|--output|--plugin|--etm)
		COMPREPLY=($(compgen -f -- "$cur"))
		return ;;
	esac
	if [[ $cur == -* ]]; then
		COMPREPLY=($(compgen -W "$(_rtframe_opts "$prog" "$cmd")" -- "$cur"))
		return
	fi
	COMPREPLY=($(compgen -f -- "$cur"))
}

complete -o filenames -F _rtframe rtframe
