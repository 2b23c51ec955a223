# tap.sh - what the shell tests share: counting and printing TAP results. Sourced. A test
# redefines dump() to show what a failed check saw.
n=0
failed=0
dump() { :; }
# No two checks of a test share a name: a failure must say which check it was.
names_seen="
"
first_of_name() {
    case $names_seen in *"
$1
"*) return 1 ;; esac
    names_seen="$names_seen$1
"
}
ok() {
    n=$((n + 1))
    if first_of_name "$1"; then echo "ok $n - $1"; else
        failed=$((failed + 1))
        echo "not ok $n - $1 (another check has this name)"
    fi
}
not_ok() {
    n=$((n + 1))
    failed=$((failed + 1))
    first_of_name "$1" || set -- "$1 (another check has this name)"
    echo "not ok $n - $1"
    dump | sed 's/^/# /' | head -40
}
check() { if eval "$2"; then ok "$1"; else not_ok "$1"; fi; }
finish() { echo "1..$n"; [ "$failed" -eq 0 ]; }
# isolate_home DIR: the user's own state, data and configuration stay out of reach of a test:
# HOME and the XDG folders point into DIR, whatever the environment the suite was started with.
isolate_home() {
    export HOME=$1 XDG_STATE_HOME=$1/.local/state XDG_DATA_HOME=$1/.local/share \
        XDG_CONFIG_HOME=$1/.config
}
# use_seed: random input replays: the seed (FB_TEST_SEED, else a new one) is printed with the
# results, and bash's RANDOM, random_text and random_bytes draw from it.
use_seed() {
    seed=${FB_TEST_SEED:-$((RANDOM * 32768 + RANDOM))} # below 2^30: awk takes it whole
    echo "# random seed $seed (replay with FB_TEST_SEED=$seed)"
    RANDOM=$seed
}
# random_text N CHARS: N characters taken from the list CHARS; random_bytes N: N bytes of any
# value. Both are the same for the same seed.
random_text() {
    CHARS=$2 LC_ALL=C awk -v n="$1" -v seed="$seed" 'BEGIN {
        srand(seed); set = ENVIRON["CHARS"]
        for (i = 0; i < n; i++) printf "%s", substr(set, int(rand() * length(set)) + 1, 1) }'
}
random_bytes() {
    LC_ALL=C awk -v n="$1" -v seed="$seed" 'BEGIN {
        srand(seed); for (i = 0; i < n; i++) printf "%c", int(rand() * 256) }'
}
