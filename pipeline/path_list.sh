# path_list.sh — sourced by the scripts that take one PATH per packing
# (packing_sums.sh, check_results.sh, branch_rows.sh): a single argument
# @LIST stands for the paths in the file LIST, separated by white space, as
# Make's $(file ...) writes them.  A scene's packings (2340 for the paper
# grid) are more than one command line holds under a long DATA path.
#   expand_path_list "$@"   sets the array `paths` to the paths; exits 3,
#                           naming LIST, when LIST cannot be read
expand_path_list() {
    if [ $# -eq 1 ] && [[ $1 == @* ]]; then
        local list=${1#@}
        [ -r "$list" ] || { echo "$(basename "$0"): $list: cannot read (the @LIST of paths)" >&2; exit 3; }
        read -r -d '' -a paths < "$list" || true
    else
        paths=("$@")
    fi
}
