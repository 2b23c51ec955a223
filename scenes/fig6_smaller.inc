# Included (a .inc is not a scene on its own) by the Fig. 6 scenes after a run with a thicker spring: every peak angle and every
# largest speed is smaller than the kept ones of the thinner spring; then these become the kept.
expect peak q1 < $q1
expect peak q2 < $q2
expect peak q3 < $q3
expect maxabs w1 < $w1
expect maxabs w2 < $w2
expect maxabs w3 < $w3
keep q1 peak q1
keep q2 peak q2
keep q3 peak q3
keep w1 maxabs w1
keep w2 maxabs w2
keep w3 maxabs w3
