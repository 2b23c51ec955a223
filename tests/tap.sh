# tap.sh - what the shell tests share: counting and printing TAP results. Sourced. A test
# redefines dump() to show what a failed check saw.
n=0
failed=0
dump() { :; }
ok() { n=$((n + 1)); echo "ok $n - $1"; }
not_ok() { n=$((n + 1)); failed=$((failed + 1)); echo "not ok $n - $1"; dump | sed 's/^/# /' | head -40; }
check() { if eval "$2"; then ok "$1"; else not_ok "$1"; fi; }
finish() { echo "1..$n"; [ "$failed" -eq 0 ]; }
# isolate_home DIR: the user's own state, data and configuration stay out of reach of a test:
# HOME and the XDG folders point into DIR, whatever the environment the suite was started with.
isolate_home() {
    export HOME=$1 XDG_STATE_HOME=$1/.local/state XDG_DATA_HOME=$1/.local/share \
        XDG_CONFIG_HOME=$1/.config
}
