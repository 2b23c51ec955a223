#!/usr/bin/env bash
# isolation_test.sh - no test can reach the user's own files: the suite's HOME and XDG folders
# are the build folder's, and every shell test that makes a scratch folder moves them into it
# (isolate_home, directly or through tmux.sh or scratch.sh). Prints TAP.
# Usage: isolation_test.sh TEST_HOME TESTS_DIR
set -u
test_home=$1
tests=$2
. "$tests/tap.sh"
for var in HOME XDG_STATE_HOME XDG_DATA_HOME XDG_CONFIG_HOME; do
    check "$var is under the suite's own folder" '[ "${!var#"$test_home"}" != "${!var}" ]'
done
for script in "$tests"/*_test.sh "$tests"/*_tui.sh "$tests"/tui_abuse.sh; do
    [ "$script" -ef "$0" ] && continue
    grep -q 'mktemp -d' "$script" || continue
    check "$(basename "$script") keeps HOME and XDG in its scratch folder" \
        'grep -q -E "isolate_home|tmux\.sh|scratch\.sh" "$script"'
done
finish
