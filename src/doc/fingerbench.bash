# bash completion for fingerbench(1): its options (read from `fingerbench --help`, so they
# stay the program's own), the themes, files for --csv, --merge and --allow-write, and scene
# files or the names of installed scenes for the rest.
_fingerbench() {
    local cur=${COMP_WORDS[COMP_CWORD]} prev=${COMP_WORDS[COMP_CWORD - 1]}
    COMPREPLY=()
    case $prev in
    --csv | --merge)
        compopt -o filenames 2>/dev/null
        COMPREPLY=($(compgen -f -- "$cur") $(compgen -W "-" -- "$cur"))
        return ;;
    --allow-write)
        compopt -o filenames 2>/dev/null
        COMPREPLY=($(compgen -d -- "$cur"))
        return ;;
    --theme)
        COMPREPLY=($(compgen -W "dark light mono" -- "$cur"))
        return ;;
    -c | --max-lines | --shard)
        return ;;
    esac
    if [[ $cur == -* ]]; then
        local options
        options=$("${COMP_WORDS[0]}" --help 2>/dev/null |
            grep -oE -- '(^|[ ,])--?[a-zA-Z][a-zA-Z-]*' | tr -d ' ,' | sort -u)
        COMPREPLY=($(compgen -W "$options" -- "$cur"))
        return
    fi
    compopt -o filenames 2>/dev/null
    local names
    names=$("${COMP_WORDS[0]}" --headless -c 'help scenes' 2>/dev/null |
        awk '/^    [^ ]/ { print $1 }')
    COMPREPLY=($(compgen -f -X '!*.scene' -- "$cur") $(compgen -f -X '!*.inc' -- "$cur")
        $(compgen -d -- "$cur") $(compgen -W "$names" -- "$cur"))
}
complete -F _fingerbench fingerbench
