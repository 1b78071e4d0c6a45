# Protocol "bodylength_exit": a corner stay ends only when the head has been out of the corner
# region for longer than the time the rod needs to travel one body length, l_r / v_r = 15 mm /
# 1.74 mm/s = 8.6 s.
# Rationale: the paper chooses d_c so that "movement involving a brief loss of contact" still
# counts as interaction with the corner (Sec. spatial distribution); a rod that has not moved a
# body length away has not left the corner.  One choice (what ends a stay), fixed a priori from
# l_r and v_r, not fitted to the paper's numbers.
analysis:
  stay_end_rule: min_exit
  min_exit_s: 8.6
