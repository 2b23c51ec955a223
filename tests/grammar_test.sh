#!/usr/bin/env bash
# The command language says precisely what is wrong with a scene's line, and refuses what makes
# no sense: the word meant is chosen among those the grammar takes in that slot; view commands
# are checked by their grammar headless too; a sweep, solve or fit varies only the model.
# Each case is a one-line scene that must fail with file:line:column and the message.
# Prints TAP. Usage: grammar_test.sh FINGERBENCH
set -u
. "$(dirname "$0")/scratch.sh"

# refused NAME LINE PATTERN: the scene holding LINE fails (status 2) saying PATTERN.
refused() {
    line "$2"
    run "$1" 2 "$3" s.scene
}

# ---- did you mean: among the words valid in that slot ----
refused "'=' in expect means '=='" 'expect peak defl = 12mm' \
    "s.scene:1:18: expect: unexpected '=' \(did you mean '=='\? usage: expect \[p5\|p50\|p95\] WHAT <\|<=\|>\|>=\|== VALUE"
refused "an unknown column after peak: the columns it is closest to" 'expect peak q4 < 3deg' \
    "s.scene:1:13: peak: no column 'q4' \(did you mean 'q1', 'q2' or 'q3'\?\)"
refused "a misspelt summary: the summary meant" 'expect peek q1 < 3deg' "s.scene:1:8: expect: unexpected 'peek' \(did you mean 'peak'\?"
for word in quit exit :q; do
    refused "'$word' headless: a scene ends at its end" "$word" \
        "s.scene:1:1: '$word' is not a command: a scene ends after its last line \(Ctrl-C stops it\)"
done
refused "a misspelt material" 'material nylonn' "s.scene:1:10: no material 'nylonn'.*did you mean 'nylon'"
refused "thickness of a joint that does not exist" 'thickness 4 0.5' \
    "s.scene:1:11: thickness: the joint must be 1..3 \(MCP, PIP, DIP\), not '4'"
refused "stiffness of joint 0" 'stiffness 0 paper' "s.scene:1:11: stiffness: the joint must be 1..3"
refused "a misspelt parameter to sweep: the model's meant" 'sweep dampng 0 1e-3 step 1e-4' \
    "s.scene:1:7: sweep: 'dampng' is not a number parameter \(did you mean 'damping'\?\)"
line 'sweep threds 1 2 step 1'
run "never a setting that is no model parameter" 2 \
    "s.scene:1:7: sweep: 'threds' is not a number parameter, power or force" s.scene
check "... so 'threads' is not suggested" '! grep -q threads err'

# ---- view commands: checked headless by their grammar ----
refused "theme nosuch" 'theme nosuch' \
    "s.scene:1:7: theme: unexpected 'nosuch' \(usage: theme \[dark\|light\|mono\]\)"
refused "theme drak: the theme meant" 'theme drak' "s.scene:1:7: theme: unexpected 'drak' \(did you mean 'dark'\?"
refused "window nan" 'window nan' "s.scene:1:8: window: 'nan' is not a number"
refused "window -1s" 'window -1s' "s.scene:1:8: window: the span -1 s is out of range \(valid: 1 s .. 3600 s\)"
refused "window 2 hours" 'window 120min' "s.scene:1:8: window: the span 7200 s is out of range"
refused "pin a b: one label word" 'pin a b' "s.scene:1:7: pin: unexpected 'b' \(usage: pin \[LABEL\]\)"
refused "unpin without a label" 'unpin' "s.scene:1:1: unpin: a word is missing at the end \(usage: unpin LABEL\|all\)"
line 'theme light' 'window 20 s' 'window follow' 'pin "a b"' 'unpin all' 'plot angles'
run "view commands that read are still accepted (and do nothing headless)" 0 "" s.scene

# ---- what makes no sense ----
refused "the same parameter on both sweep axes" 'sweep k1 1 2 step 1 x k1 1 2 step 1' \
    "s.scene:1:23: sweep: k1 is on both axes; .x. takes another parameter"
refused "an empty column list" 'sweep k1 1 2 step 1 columns ,,,' \
    "s.scene:1:29: sweep: ',,,' is not a list of columns \(names joined by single commas\)"
refused "an empty name in a material list" 'sweep k1 1 2 step 1 material abs,,nylon' \
    "s.scene:1:30: sweep: 'abs,,nylon' is not a list of materials"
refused "an empty column list in expect trace" 'expect trace a.csv within 1deg columns ,' \
    "s.scene:1:40: expect: ',' is not a list of columns"
refused "an empty name in fit's list" 'fit k1,,k2 to a.csv' \
    "s.scene:1:5: fit: 'k1,,k2' is not a list of parameters"
for case in 'sweep threads 1 2 step 1' 'sweep k1 1 2 step 1 x rate 50 100 step 50' \
    'fit rate to a.csv' 'solve rtol for q1 = 3deg in 1e-6 1e-3'; do
    refused "not a model parameter: $case" "$case" \
        "s.scene:1:[0-9]+: ${case%% *}: '[a-z]+' is a setting of how runs are computed, not of the model"
done
refused "a negative gain" 'control q1 pid kp -1 target 30deg' \
    "s.scene:1:19: control: kp -1 is below 0"
refused "a negative ki" 'control q1 pid kp 1 ki -0.1 target 30deg' "s.scene:1:24: control: ki -0.1 is below 0"
line 'sweep thickness 0.4mm 0.6mm step 0.2mm x k1 1e-4 2e-4 step 1e-4 run 0.1s'
run "a sweep over two parameters still runs" 0 "" s.scene

finish
