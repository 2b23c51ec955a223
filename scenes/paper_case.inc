# The paper's actuation, shared by the Fig. 6 and Fig. 7 scenes: 3.4 W/cm for 20 s, then off,
# to 45 s. The summary restarts after the first second, once the sag under gravity from the
# straight start has settled: that transient moves the finger at a speed set by gravity and
# damping, not by the spring (README, The model: the paper's claims), and would hide what
# Fig. 6 compares.
power 3.4W/cm
at 20s power off
run 1s
summary clear
run to 45s
