# replicate: configuration of the Kapadia & Kudrolli SPR replication.
# Units are the paper's: mm, s, rad.  Every key is validated against
# workflow/schemas/config.schema.yaml before anything runs; an override file given
# with `--configfile` is deep-merged into this one (only the keys it names change).
# "paper:" = where the value comes from; "choice:" = the paper is silent, this is ours.

# Root of every random stream: shard k of experiment E draws from
# SeedSequence(seed, spawn_key=(crc32(E), k)), independent of --cores and of the order
# of experiments.  choice.
seed: 20260214

model:
  v_r_mm_s: 1.74          # v_r, propulsion speed (mm/s); paper: fit of Eq. (1), Fig. 3(c)
  l_r_mm: 15.0            # l_r, rod length = mean end-to-end length l_e (mm); paper: Sec. kinematic model
  D_t_mm2_s: null         # D_t (mm^2/s); null = D_r l_r^2 / 4, paper: Sec. IV B
  dt_s: 0.005             # dt, Euler-Maruyama step (s); choice (not stated): v_r dt = 0.0006 l_r.  <tau>
                          # at Pe 13 is ~5 % above its dt -> 0 limit here (order-1/2 convergence with the
                          # wall rule; docs/model.md, "Time step"), small beside the factor 3.8 to the
                          # paper's 37 s; kept for cost (each halving costs 2x for ~1.5 %)
  sliding: slide_excess   # head-sliding realisation (open item 5): slide_excess | slide_all | project;
                          # choice, see replicate.dynamics docstring
  wall_rule: excess       # what a head hitting a wall loses: excess (the motion beyond the wall, the
                          # head lands on it) | zero_normal (the paper's words, Sec. IV B: "the
                          # velocity component normal to the boundary, at the head-end, is set to
                          # zero": the head keeps its gap); choice: excess, the kinematic model's
                          # reading (Sec. kinematic model); zero_normal is a sensitivity variant
  corner_normal: vertex   # under zero_normal, the normals a corner removes: vertex (one, the direction
                          # from the vertex to the head) | per_wall (each crossed wall's: the head's
                          # motion projected onto the chamber's tangent cone); paper: silent (a corner
                          # has two normals); must be vertex under excess (replicate.dynamics docstring)
  head_rule_realisation: exact  # how the head rule's linearised correction (axial shift + rotation, lever l/2)
                          # is realised: exact (repeated until the head is at its target) | single_correction
                          # (applied once; a head still beyond the wall: the rod translated onto it);
                          # paper: silent; choice: exact.  Identical at this dt (tests/test_reference.py);
                          # at v_r dt >= 0.1 l_r they differ (replicate.dynamics.model.REALISATIONS)
  body_rule: redraw       # a step whose body a wall would cross (only possible at a convex corner of a
                          # non-convex chamber, the L-shape's notch) is redrawn like a tail outside |
                          # none (ends only: the body may pass through the corner); paper: silent (it
                          # checks head and tail), choice: the rod is rigid (target polygon)
  dt_follows_length: false  # D_t = D_r l(t)^2/4 with the fluctuating length (open item 7); choice: no
  max_retries: 100        # redraws of a step whose tail would leave (open item 6); choice
  length:                 # Sec. IV E (used by experiments with length_fluctuations: true)
    D_l_mm2_s: 3.6        # D_l (mm^2/s); paper: Sec. IV E, SI Fig. "Length fluctuations"
    l_min_mm: 7.5         # l_min = 0.5 l_r (mm); paper main text (the SI says 10 mm)
    l_max_mm: 22.5        # l_max = 1.5 l_r (mm); paper main text (the SI says 20 mm)

# Chambers (Fig. 1, Fig. 2): shape circle (size = radius R), square (size = side l),
# lshape (size = long side; our choice for the unspecified polygon of Fig. 1(d), see
# replicate.geometry.l_shape), or polygon with explicit CCW vertices.
chambers:
  square40: {shape: square, size_mm: 40.0}   # paper: l = 4 cm
  circle20: {shape: circle, size_mm: 20.0}   # paper: R = 2 cm
  lshape40: {shape: lshape, size_mm: 40.0}   # choice: L-shape, long sides 4 cm

analysis:
  d_c_mm: 3.0               # d_c, corner region radius (mm); paper: Sec. spatial distribution
                            # (boundary region width d_b = d_c / sqrt 2 follows)
  sample_interval_s: 1.0    # interval at which trajectories are analysed (s) (open item 2); choice:
                            # the experiment's analysis interval (SI: lengths sampled every 1 s);
                            # must be a whole multiple of each experiment's record_interval_s
  contact_rule: within_db   # what counts as boundary contact (open item 4): within_db |
                            # boundary_region | head_rule; choice, see replicate.observables
  stay_end_rule: any_exit   # what ends a corner stay (open item 3): any_exit | min_exit; choice
  min_exit_s: 2.5           # with min_exit: shortest exit that ends a stay (s); choice: the 2.5 s
                            # stroke-averaging interval of Sec. spatial distribution
  burn_in_s: 200.0          # discarded start of every shard (s); choice: > 20 l_r / v_r
  tau_split_s: 35.0         # split of P(tau) into short and long stays (s); paper: Fig. 9(c,d)
  tau_fit: ml               # exponential fits of P(tau) (open item 8): ml | loglinear; choice: ml
  tau_bin_s: 5.0            # bin width of P(tau) for plots and the loglinear fit (s); choice
  psi_fit: moments          # Gaussian fit of P(psi_c): moments | lsq; choice: moments
  psi_bin_rad: 0.1          # bin width of P(psi_c) and of the psi_b maps (rad); choice
  bootstrap_resamples: 2000 # resamples for bootstrap CIs; choice
  stay_resamples: 1000      # rod resamples of the corner-stay statistics (<tau>, tau_a, tau_b: replicate.fits.
                            # survival); one count for the figures, the sensitivity study and the readings, so one
                            # run's <tau> has one CI everywhere; choice
  # no block length here: every interval resamples a run's rods where it has 16, else blocks of each rod
  # >= 5 integrated autocorrelation times of the resampled series, measured (replicate.fits.units)

# Simulations.  Each experiment is n_shards shards (one random stream and one job each) of
# `lanes` rods each (default 1), every rod simulated for shard_duration_s (burn-in included) and
# analysed as one independent unit; the layout comes from here, never from --cores.
# The Pe = 13 square runs feed fig3b, fig3cd, fig5, fig8 and fig9 and run once.
experiments:
  square_pe13:              # paper: Pe = 13 matches the experiment (Sec. IV B)
    chamber: square40
    Pe: 13.0
    length_fluctuations: false
    n_shards: 1               # random streams (one Generator and one job each)
    lanes: 16                 # rods per shard, advanced together by the lane kernel; each rod is
                              # one statistical unit (own burn-in, stays censored at its ends)
    shard_duration_s: 12600.0 # per rod, burn-in included: 16 x 12400 s analysed = 198400 rod-s, the
                              # same as the earlier 8 x (25000 - 200) s; SE(<tau>) = 1.5 % (n = 7600 stays).
                              # Censoring bias on <tau> ~ (E[tau^2]/E[tau] - E[tau]) / 12400 s = 0.1 %
    record_interval_s: 0.1
  square_pe13_dl:           # paper: Sec. IV E, D_l = 3.6 mm^2/s
    chamber: square40
    Pe: 13.0
    length_fluctuations: true
    n_shards: 1
    lanes: 16
    shard_duration_s: 12600.0
    record_interval_s: 0.1
  circle_pe9.5:             # paper: circle, v_h = 1.25 mm/s gives Pe = 9.5 (Sec. IV B)
    chamber: circle20
    Pe: 9.5
    v_r_mm_s: 1.25
    length_fluctuations: false
    n_shards: 1
    lanes: 16                 # 16 rods: an interval rests on >= 16 independent units (replicate.fits.units)
    shard_duration_s: 1400.0  # per rod, burn-in included: 16 x 1200 s analysed, the 19200 rod-s of the earlier
                              # 4 x 4800 s (|psi_b| relaxes to psi_o in < 60 s: Eq. (7), Fig. 4(d))
    record_interval_s: 0.1

# One entry per figure target (src/replicate/figures/<target>.py).  `roles` names the runs a figure
# measures, by what they are to it, so a figure can be pointed at other runs with an override file.
targets:
  fig3b:
    roles: {run: square_pe13}           # paper: Fig. 3(b), the square at Pe = 13
  fig3cd:
    roles: {run: square_pe13}           # paper: Fig. 3(c,d)
    step_run_s: 1500.0                  # s per rod after the burn-in of the run recorded at every step (16 rods):
    step_run_steps: 3000                # ... or this many steps, if longer (a coarse dt); choice: the sliding law
                                        # measured at the dynamics' resolution, v_h_fit_step (issue 48).  At dt =
                                        # 0.005 s a step's velocity is mostly noise (sqrt(2 D_t / dt) ~ 14 mm/s):
                                        # 16 x 300 s gave se(v_h) 0.033 mm/s, 16 x 1500 s about 0.015
  fig8:
    roles: {rigid: square_pe13, fluct: square_pe13_dl}   # paper: Fig. 8(b) D_l = 0, 8(c) D_l = 3.6 mm^2/s
  fig9:
    roles: {rigid: square_pe13, fluct: square_pe13_dl}   # paper: Fig. 9, without and with length fluctuations
  fig4d:
    R_mm: 20.0                          # paper: Fig. 4(d)
    psi0_over_psio: [0.01, 0.25, 0.5]   # paper: psi_b(0) = 0.01, 0.25, 0.5 psi_o
    duration_s: 60.0                    # choice: long enough to converge
  fig4e:
    R_mm: [11.25, 15.0, 20.0, 30.0, 45.0, 60.0]  # R/l_r = 0.75 .. 4; choice: around the paper's R/l_r ~ 1.3
    Pe: 9.5                             # paper: circle simulations
    v_r_mm_s: 1.25                      # paper: circle simulations
    n_shards: 1
    lanes: 16                           # 16 rods x 1400 s per radius (>= 16 units: replicate.fits.units), the
    shard_duration_s: 1400.0            # analysed rod-s of the earlier 4 x 5000 s
    record_interval_s: 0.1              # frames (s), as the circle_pe9.5 run (whose R = 20 mm it reuses)
  fig5:
    Pe: [1.0, 2.0, 4.0, 8.0, 13.0, 20.0, 30.0, 45.0, 60.0, 80.0, 110.0, 150.0, 200.0]  # choice: brackets 37 s
    levels_s: [29.0, 37.0, 45.0]        # paper: <tau_exp> = 37 +- 8 s
    split_fits: true                    # tau_a, tau_b, tau_b/tau_a at every Pe (panel b); choice: does a shift
                                        # of Pe give the paper's P(tau) (Fig. 9(d): 15 s, 58 s at Pe 13)?
    chamber: square40                   # paper: Fig. 5, the 40 mm square (also fig7's chamber)
    n_shards: 1
    lanes: 16                           # rods per run; choice: the censoring bias on <tau>,
                                        # (E[tau^2]/E[tau] - E[tau]) / (rod duration - burn-in), stays
                                        # <= 0.4 % (0.2 se) at every Pe (measured E[tau^2]/E[tau] = 1.6 s
                                        # at Pe 1 ... 599 s at Pe 200), burn-in <= 4 % of the cost
    shard_duration_s: by_pe            # per rod, burn-in included: each Pe's from durations_by_pe, by its rule
                                        # (replicate.figures.fig5.duration_at), so a new Pe list needs none by
                                        # hand; or one number, or one per Pe (issue 52)
    # the rule's table, per rod, burn-in included, sized for se(<tau>) <= 2 %: the analysed rod-time of the
    # earlier 4 x [20000, ..., 540000] s runs, 16 x (d - 200) s = 4 x (D - 200) s, where we measured
    # se/<tau> = 1.0 % (Pe 1) ... 1.5 % (Pe 20), 1.8, 2.0, 2.1, 2.2, 2.2, 2.3, 2.4 % (Pe 30 ... 200).
    # The Pe = 13 point is the square_pe13 run (16 x 12600 s, 1.3 %).  A Pe between two of the table's:
    # interpolated in log Pe and log duration; below Pe 1: Pe 1's; above Pe 200: in proportion to Pe (the
    # analysed rod-time grows ~ 700 s x Pe from Pe 20 on, as <tau> does)
    durations_by_pe:
      Pe: [1.0, 2.0, 4.0, 8.0, 13.0, 20.0, 30.0, 45.0, 60.0, 80.0, 110.0, 150.0, 200.0]
      shard_duration_s: [5150.0, 5150.0, 5150.0, 7650.0, 12600.0, 15150.0, 20150.0, 32650.0,
                         42650.0, 57650.0, 75150.0, 102650.0, 135150.0]
    record_interval_s: 1.0
  fig6b:
    roles: {run: circle_pe9.5}          # paper: Fig. 6(b), R = 20 mm, Pe = 9.5
    duration_s: 600.0                   # paper: 10 min trajectory, Pe = 9.5
  fig7:
    Pe: [200.0, 13.0, 1.0]              # paper: high / intermediate (13) / low (1); choice: 200 for "high"
    duration_s: 600.0                   # choice: 10 min, as Fig. 2(a)
    record_interval_s: 0.1              # s, the trajectories' frames (choice: smooth paths; was fixed in code)
  polygon:                              # model analogue of Fig. 1(d) / Movie S3 (no paper numbers)
    chamber: lshape40                   # choice: the L-shape (the paper's polygon is unspecified)
    Pe: [1.0, 13.0, 100.0]              # choice: the three regimes, as the invariant tests
    n_shards: 1
    lanes: 16                           # 16 rods x 4000 s analysed per Pe and rule
    shard_duration_s: 4200.0
    record_interval_s: 1.0              # frames at the analysis interval (s)
    duration_s: 600.0                   # the trajectory drawn in panel (a): 10 min, as Fig. 6(b)
  corner_angle:                         # beyond the paper (docs/model.md, "Beyond the paper"): no paper numbers
    sides: [3, 4, 5, 6, 8, 12]          # regular n-gons: interior angles 60, 90, 108, 120, 135, 150 deg; choice
    apex_angles_deg: [90, 92.5, 95, 97.5, 100, 105, 108]   # hexagons with one corner of this angle (deg) and five of
                                        # (720 - alpha)/5 = 122-126 deg (geometry.apex_hexagon_vertices): angles no
                                        # regular polygon has; 90 and 108 repeat the square's and pentagon's in the
                                        # same family, so the step's width is measured in one chamber shape; 92.5
                                        # and 97.5 resolve the step where it is sharp (Pe 200: <tau> falls 7x from
                                        # 90 to 95 deg); choice
    arrival_bin_deg: 15.0               # bins of the arrival heading psi_c - psi_bis (deg) in the figure; choice
    side_mm: 40.0                       # every polygon's side (mm); choice: the paper's square (n = 4 is it), so the
                                        # wall run between corners is the same for every angle (module docstring)
    square_chamber: square40            # the chamber whose runs n = 4 reuses (must be the square of side side_mm)
    Pe: [1.0, 13.0, 60.0, 200.0]        # low (its stays, ~1.3 s, sit at the 1 s sampling floor: no claim is made
                                        # at Pe 1), the paper's, where our square's <tau> reaches 37 s (fig5), and
                                        # a low-noise one to see the step sharpen; choice
    lanes: 16                           # rods per run
    shard_duration_s: [1700.0, 2200.0, 3200.0, 6000.0]  # per rod and Pe, burn-in included; choice: ~1000 stays
                                        # per run at Pe 13 in the square (se(<tau>) ~ 3 %), longer where stays are
                                        # longer; n = 4 reuses the longer main runs
    record_interval_s: 1.0              # frames at the analysis interval (s)
    noise:                              # which noise frees the rod: alpha = 90 deg (the 40 mm square)
      Pe: 13.0                          # paper: Pe = 13
      D_t_factors: [0.0, 0.25, 0.5, 1.0, 2.0]   # D_t / (D_r l_r^2/4) at the default D_r (0 to 2x)
      D_r_factors: [0.25, 0.5, 1.0, 2.0, 4.0]   # D_r / D_r(Pe 13) at the default D_t (factor 1: the main run)
      lanes: 16
      shard_duration_s: 2200.0          # per rod (s), burn-in included
    vertex:                             # rods started at a vertex on its bisector (D_t = 0 and default), every angle
      Pe: 13.0
      lanes: 16
      duration_s: 300.0                 # followed from t = 0 (s); choice: 30 x the default <tau> at 90 deg
      record_interval_s: 0.1            # s; resolution of the first exit times
      within_mm: 0.5                    # head this close to the vertex (mm): "at the vertex", where the heading's
                                        # diffusion is measured; choice: 1/6 of d_c, ~ the head's step in 0.1 s
  corner_escapes:                       # beyond the paper (docs/model.md): rods from the 90-degree vertex, D_t = 0
    chamber: square40                   # the 40 mm square (its vertex 0); the paper's chamber
    Pe: 13.0                            # paper: Pe = 13
    lanes: 256                          # rods per rule and dt; the study asks for >= 256
    duration_s: 1500.0                  # followed from t = 0 (s); choice: ~3x the mean escape under the default
                                        # rule (~430 s), so most rods escape and the rest are censored
    record_interval_s: 1.0              # s; the analysis' sampling interval, so an escape is the end of a corner
                                        # stay as everywhere else (measured, default rule, dt 0.005 s: mean escape
                                        # 404, 426, 439 s sampled every 0.1, 1, 2 s: brief excursions are missed)
    dt_s: [0.005, 0.0025, 0.00125, 0.000625]   # time steps (s) for the extrapolation to dt -> 0; choice: the
                                        # default and 2, 4, 8x finer (slide_all's rate still moves between them;
                                        # docs/model.md); the finest step costs half the target
    sliding: [slide_excess, slide_all, project]   # every head-sliding realisation (model.sliding)
    walls:                              # every wall rule (model.wall_rule) and, under zero_normal, corner normal
      - {wall_rule: excess}
      - {wall_rule: zero_normal, corner_normal: vertex}
      - {wall_rule: zero_normal, corner_normal: per_wall}
    default_Dt_duration_s: 300.0        # the comparison run with the default D_t (s): its mean escape is ~11 s
  movies:                               # Movies S4-S6 (SI, "Movies"), target movies (docs/usage.md, "Movies")
    movies:                             # one rod each; paper: S4 circle R = 2 cm, S5 square l = 4 cm,
      S4: {chamber: circle20, Pe: 9.5, v_r_mm_s: 1.25}   # S6 polygon, l_r = 15 mm; Pe not stated:
      S5: {chamber: square40, Pe: 13.0}                  # choice: each chamber's main simulations'
      S6: {chamber: lshape40, Pe: 13.0}
    duration_s: 600.0                   # simulated time shown (s), after the burn-in; paper: 600 s
    frame_interval_s: 0.25              # s of simulated time per frame; paper: 4 fps
    fps: 40.0                           # frames per second of movie; paper: played at 40 fps
    trail_s: 30.0                       # fading trail of the head (s); choice: ~4 body lengths at v_r
    px_per_mm: 10.0                     # resolution (px/mm): 448 x 480 px for the 40 mm chambers; choice
    block_s: 60.0                       # shortest block for the se of the movies' time shares (s); choice; also
                                        # >= 5 integrated autocorrelation times, and no interval from < 16 blocks
  fig2d:
    lr_over_l: [2.0, 1.0, 0.5]          # paper: l_w / l = 2, 1, 0.5 (Fig. 2(d)); l = l_r / ratio here: squares of
                                        # 7.5, 15, 30 mm for our 15 mm rod (the paper's 10, 20, 40 mm for 20 mm
                                        # worms); choice: the ratio, which sets the geometry, not the size
    Pe: 13.0
    n_shards: 1
    lanes: 16                           # 16 rods x 2600 s per chamber (>= 16 units: replicate.fits.units), the
    shard_duration_s: 2600.0            # analysed rod-s of the earlier 4 x 10000 s within 2 %
    record_interval_s: 1.0

# The choices the paper leaves open, each declared once (replicate.choices).  Per choice: `key`, the
# config key it sets (its default is that key's value above); `what` it is (and its unit); what the
# `paper` says (a quote, or "silent"); whether it `needs` new runs or only a re-analysis of the same
# runs; `values`, the alternatives the sensitivity study tries one at a time (a list, or a mapping
# variant name -> value; a variant is named `variant` with the value: dt0.01, sliding_project, ...);
# `also`, keys every alternative sets with it; `search`, the readings search's grid (a list of at most 32
# values, each once; all grids together at most 4096 simulation cells and 10^7 readings in their full
# factorial: replicate.choices.MAX_FACTORIAL), if it searches the choice.  The sensitivity study, the readings search and the
# protocols (declared scenarios, which set these keys) all derive from here: adding a choice is one
# entry here, plus its implementation (the config key in the schema and the code that reads it).
choices:
  dt_s:
    key: model.dt_s
    what: time step dt (s)
    paper: silent
    ask: "What time step dt did your Euler-Maruyama integration use?"   # the question to the authors that would settle it (results/reports/questions.md)
    needs: runs
    variant: dt
    values: [0.00125, 0.0025, 0.01, 0.02, 0.05, 0.1, 0.25, 1.0]   # converged .. 0.12 l_r/v_r (must divide 1 s)
    search: [0.005, 0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 0.86207, 1.0, 1.72414, 2.0, 4.0]   # converged (0.005 s,
                                # 0.0006 l_r/v_r) up to 4 s = 0.46 l_r/v_r, where one step moves the rod half
                                # its length; 0.86207 and 1.72414 s are 0.1 and 0.2 l_r/v_r, where
                                # the discretisation itself starts to act
  sliding:
    key: model.sliding
    what: head-sliding realisation
    paper: "silent (Sec. IV B: the head 'slides' along the wall)"
    ask: "When the head slides along a wall, how is the removed motion passed to the rest of the rod: is only the head's motion beyond the wall removed, is the whole rod moved with the head, or is the head's velocity projected onto the wall?"   # the question to the authors that would settle it (results/reports/questions.md)
    needs: runs
    variant: sliding_
    values: [slide_all, project]
    search: [slide_excess, slide_all, project]
  wall_rule:
    key: model.wall_rule
    what: what a wall hit removes
    paper: "Sec. IV B: 'the velocity component normal to the boundary, at the head-end, is set to zero'"
    ask: "Does a wall contact remove only the head's motion beyond the wall (the head lands on it), or the whole normal component of the head's velocity in that step?"   # the question to the authors that would settle it (results/reports/questions.md)
    needs: runs
    variant: wall_
    values: [zero_normal]       # the paper's literal wall rule
    search: [excess, zero_normal]
  corner_normal:
    key: model.corner_normal
    what: normals a corner removes (literal wall rule)
    paper: "silent: at a corner the boundary has two normals (Sec. IV B speaks of one)"
    ask: "Where the head touches both walls of a corner, which normal component(s) are set to zero?"   # the question to the authors that would settle it (results/reports/questions.md)
    needs: runs
    variant: corner_
    also: {model.wall_rule: zero_normal}
    values: [per_wall]
    applies: {model.wall_rule: zero_normal}   # a search dimension only where this holds (vertex elsewhere)
    search: [vertex, per_wall]
  head_rule_realisation:
    key: model.head_rule_realisation
    what: realisation of the head rule's correction
    paper: "silent (Sec. IV B: the normal velocity component at the head-end is set to zero)"
    ask: "How is the head rule's correction applied within one step: as one exact projection, or as a single linearised correction (an axial shift and a rotation about the centre)?"   # the question to the authors that would settle it (results/reports/questions.md)
    needs: runs
    variant: realisation_
    values: []                  # not varied at the converged step: the two agree there (tests/test_reference.py)
    applies: {model.wall_rule: zero_normal, model.sliding: [slide_excess, slide_all]}  # where the two differ:
                                # under excess, and under project, they take the same steps (docs/model.md)
    applies_min: {model.dt_s: 0.862}  # coarse steps only, v_r dt >= 0.1 l_r (1.74 x 0.862 / 15 = 0.1)
    search: [exact, single_correction]
  length_bounds_mm:
    key: model.length
    what: length bounds (mm)
    paper: "main text: 0.5-1.5 l_r; SI: l_e between 10 and 20 mm"
    ask: "Between which bounds does the fluctuating length l(t) move: 0.5-1.5 l_r (main text) or 10-20 mm (SI)?"   # the question to the authors that would settle it (results/reports/questions.md)
    needs: runs                 # acts on the D_l run only
    values: {bounds_si: {l_min_mm: 10.0, l_max_mm: 20.0}}   # the SI's l_e min, max
    labels: {bounds_si: 10-20 (SI)}
    search: [{l_min_mm: 7.5, l_max_mm: 22.5}, {l_min_mm: 10.0, l_max_mm: 20.0}]
  dt_follows_length:
    key: model.dt_follows_length
    what: D_t follows l(t)
    paper: silent
    ask: "With length fluctuations, does D_t follow the instantaneous length (D_t = D_r l(t)^2/4) or stay at its l_r value?"   # the question to the authors that would settle it (results/reports/questions.md)
    needs: runs                 # acts on the D_l run only
    values: {dt_follows_length: true}
    labels: {dt_follows_length: "yes"}
    search: [false, true]
  sample_s:
    key: analysis.sample_interval_s
    what: sampling interval (s)
    paper: "silent (SI: lengths sampled every 1 s)"
    ask: "At what interval were the simulated trajectories sampled for the trapping times and angles: every step, or at the experiment's frame interval?"   # the question to the authors that would settle it (results/reports/questions.md)
    needs: analysis
    variant: sample
    values: [0.01, 0.1, 0.5, 2.5, 5.0]   # every step .. beyond 1 s
    search: [frames, 0.5, 1.0, 2.5, 5.0]   # every frame (every step for dt >= readings.runs.frames_s) or a
                                # grid, rounded up to whole frames
  d_c_mm:
    key: analysis.d_c_mm
    what: corner radius d_c (mm)
    paper: "d_c = 3 mm (Sec. spatial distribution); the region boundaries are drawn, not specified"
    ask: "Is a rod in a corner when its head is within d_c = 3 mm of the vertex, or its centre, or any point of it?"   # the question to the authors that would settle it (results/reports/questions.md)
    stated: true                # the paper states the value (3 mm, Sec. spatial distribution): varied to show how much
                                # hangs on it, not asked for; what is open is which point of the rod it measures
    needs: analysis
    variant: dc
    values: [2.0, 4.0]
    search: [2.0, 2.5, 3.0, 3.5, 4.0]   # +-1 mm around the paper's 3 mm
  min_exit_s:
    key: analysis.min_exit_s
    what: "end of a stay: exits shorter than (s) ignored"
    paper: "silent (Sec. spatial distribution: a brief loss of contact still counts as interaction)"
    ask: "What ends a corner stay: any exit of the head from the corner region, or only an exit longer than some minimum time (and which)?"   # the question to the authors that would settle it (results/reports/questions.md)
    needs: analysis
    variant: minexit
    also: {analysis.stay_end_rule: min_exit}
    values: [1.0, 2.5, 5.0, 10.0]
    search: [0.0, 1.0, 2.5, 5.0, 10.0]  # m = 0 is "any exit"; 10 s ~ a body length at v_r
  contact_rule:
    key: analysis.contact_rule
    what: boundary contact rule
    paper: silent
    ask: "What counts as boundary contact: the head within d_b of a wall, or the head rule acting?"   # the question to the authors that would settle it (results/reports/questions.md)
    needs: analysis
    variant: contact_
    values: [boundary_region, head_rule]
  tau_fit:
    key: analysis.tau_fit
    what: P(tau) fit method
    paper: "silent (Fig. 9(c,d): exponential fits)"
    ask: "How were the exponentials of P(tau) fitted: by maximum likelihood, or by a straight line through the logarithm of the binned P(tau) (with which bin width)?"   # the question to the authors that would settle it (results/reports/questions.md)
    needs: analysis
    variant: taufit_
    values: [loglinear]
    search: [ml, loglinear]
  psi_fit:
    key: analysis.psi_fit
    what: P(psi_c) fit method
    paper: "silent (Fig. 9(a,b): Gaussian fits)"
    ask: "How were the Gaussians of P(psi_c) fitted: from the samples' mean and standard deviation, or by least squares to the histogram (with which bins)?"   # the question to the authors that would settle it (results/reports/questions.md)
    needs: analysis
    variant: psifit_
    values: [lsq]
    search: [moments, lsq]
  tau_bin_s:
    key: analysis.tau_bin_s
    what: P(tau) bin width (s)
    paper: silent
    ask: "With which bin width was P(tau) histogrammed?"   # the question to the authors that would settle it (results/reports/questions.md)
    needs: analysis
    variant: taubin
    values: [2.5, 10.0]
  psi_bin_rad:
    key: analysis.psi_bin_rad
    what: P(psi_c) bin width (rad)
    paper: silent
    ask: "With which bin width was P(psi_c) histogrammed?"   # the question to the authors that would settle it (results/reports/questions.md)
    needs: analysis
    variant: psibin
    values: [0.05, 0.2]

# Named scenarios (replicate.scenarios; docs/design.md, "Scenarios"): each a file of model/analysis overrides
# (a path inside the repository).  `snakemake --cores 2 all_figures --config scenario=NAME` builds every
# figure, the scorecard and the reports of one into results/scenarios/NAME/ (runs shared through
# results/sim/ with every other scenario of the same physics).  The sensitivity study also measures each
# at its own small statistics: one column each in the default scorecard.
scenarios:
  converged: protocols/converged.yaml             # the default at dt / 4
  bodylength_exit: protocols/bodylength_exit.yaml # a stay ends after an exit of one body length's travel
  search_best: protocols/search_best.yaml         # the full-factorial readings search's best reading by
                                                  # calibration (the file says what that means)
  # One per family of calibrated readings of the search's record (replicate.records.families says
  # how each was chosen; built whole by the target family_scenarios, their scorecards kept in the record):
  family_coarse_coarser_any: protocols/families/family_coarse_coarser_any.yaml
  family_coarse_coarser_long: protocols/families/family_coarse_coarser_long.yaml
  family_coarse_coarser_short: protocols/families/family_coarse_coarser_short.yaml
  family_coarse_every_any: protocols/families/family_coarse_every_any.yaml
  family_coarse_every_long: protocols/families/family_coarse_every_long.yaml
  family_coarse_every_short: protocols/families/family_coarse_every_short.yaml
  family_fine_coarser_long: protocols/families/family_fine_coarser_long.yaml
  family_fine_every_long: protocols/families/family_fine_every_long.yaml
  family_moderate_coarser_any: protocols/families/family_moderate_coarser_any.yaml
  family_moderate_coarser_long: protocols/families/family_moderate_coarser_long.yaml
  family_moderate_coarser_short: protocols/families/family_moderate_coarser_short.yaml
  family_moderate_every_long: protocols/families/family_moderate_every_long.yaml
  family_moderate_every_short: protocols/families/family_moderate_every_short.yaml
# (protocols/withdrawn/ keeps the first search's answer as the record: not declared, it cannot build)

# The coarse-step family against the time step (replicate.coarse_step, target coarse_step): three
# readings fixed before the numbers, dt from 0.1 to 4 s; an input of the readings search's record.
coarse_step:
  rods: 32                      # rods per (reading, dt, Pe); choice: se(<tau>)/<tau> ~ 2-4 % at Pe 13
  duration_s: 20000.0           # s per rod after the 200 s burn-in; choice: as the dev scan it replaces
  resamples: 400                # rod resamples of each CI; choice: the screening's resampling
  chamber: square40             # the paper's chamber (Sec. II; Fig. 5's)
  Pe: [8.0, 13.0, 20.0, 30.0]   # Pe of each (reading, dt); choice: bracket where <tau> crosses 37 s at coarse steps
  Pe_main: 13.0                 # where <tau>, tau_a and tau_b are reported; paper: Pe = 13 (Sec. IV B)
  level_s: 37.0                 # the <tau> whose Pe is reported (s); paper: <tau_exp> = 37 s (Sec. IV B)
  fixed_sample_s: 2.5           # the fixed sampling interval (s), beside every step; paper: its longer analysis
                                # interval (2.5 s, Sec. III B)
  dt_s: {low: 0.1, high: 4.0, steps: 20}   # the time steps (s), equal ratios (1.214); choice: v_r dt from 0.012
                                # to 0.46 l_r, where the search's coarse readings calibrate (issue 48)
  # the rod is model:'s (v_r, l_r, D_t, body rule, retries; each reading sets its wall rule, the scan its dt) and
  # the stays are read with analysis:'s d_c, burn-in, tau split and bin (any exit ends a stay: the readings' rule)

# Sensitivity study: one choice at a time around the defaults above (every alternative of choices:),
# everything else fixed.  Choices that change the simulation run a small set of runs each (a mini Pe sweep for the
# Pe at which <tau> reaches 37 s, the D_l run, the circle); choices of the analysis re-analyse the
# default runs.  Statistics are smaller than the main runs': effects below 3 standard errors are
# labelled "not significant" in results/sensitivity/ranking.md.
sensitivity:
  Pe_main: 13.0                 # where <tau>, P(psi_c) and P(tau) are compared; paper: Pe = 13
  Pe: [13.0, 30.0, 60.0, 120.0]   # mini sweep for the Pe at 37 s; choice: brackets the default crossing
  circle_Pe: 9.5                # paper: circle simulations
  circle_v_r_mm_s: 1.25         # paper: circle simulations
  n_shards: 1
  lanes: 2                      # 2 rods per run (a long rod keeps the censoring bias small at Pe 120)
  shard_duration_s: 20000.0     # per rod and run; choice (se(<tau>) ~ 3 % at Pe = 13)
  fine_shard_duration_s: 10000.0 # runs recorded at every step (sampling finer than record_interval_s); 2 x 9800 s:
                                # P(psi_c)'s blocks are ~800 s there (5 tau_int of each stay's mean psi_c), so
                                # 2 x 4800 s gave 10-12 blocks, fewer than the 16 an interval needs
  circle_n_shards: 1
  circle_lanes: 16              # the circle's mean |psi_b| is a time average: its se comes from the
                                # spread over rods (t interval), >= 16 of them (replicate.fits.units)
  circle_shard_duration_s: 1400.0 # 16 x 1200 s analysed: the rod-s of the earlier 4 x 4800 s
  record_interval_s: 0.1        # frames of the study's runs (or dt, if larger)
  scenarios: [converged, bodylength_exit, search_best]  # the declared scenarios the study also measures at its
                                # statistics (null: every one); the family scenarios are built whole instead
                                # (the choices it varies, one at a time: choices: above)

# Which reading of the paper reproduces it (target `readings`, not part of all_figures; docs/model.md).
# Fixed before the search is run: the space (every choice of choices: above with a `search` grid, in a
# full factorial: replicate.readings), the score, what counts as calibrated and which claims are held
# out.  Cost on the 2-core machine: docs/model.md, "Which reading of the paper reproduces it".
readings:
  screening:
    repeats: 2                  # independent screenings with fresh random streams: every headline of the
                                # summary is recomputed on the second and marked unstable where they differ
    lanes: 4                    # rods per run of the Pe sweep
    shard_duration_s: 10000.0   # per rod, burn-in included (rounded up to whole frames): 4 x 9800 rod-s
    max_rel_se: 0.05            # se(<tau>) / <tau> at Pe_main asked for every reading: a reading
                                # above it after the 4 rods is topped up (second stage, readings.topup_plan)
    topup_safety: 1.5           # top-up rods = 4 x ((rel se / max_rel_se)^2 x this - 1), from the cell's worst
                                # reading (the se falls as 1/sqrt(rod-s)); our choice, as refine.safety
    topup_max_rod_steps: 4.0e+8 # most top-up rod-steps per cell (rods x steps per rod; our cost bound, ~10 s of
                                # kernel on one core): 200 rods at dt = 0.005 s ...
    topup_max_lanes: 2048       # ... and at most this many rods (32 shards of 64; memory of the rescreen job).
                                # A reading still above max_rel_se after them is counted in the summary
    bootstrap_resamples: 400    # of each <tau> (its se, and the replicates of the Pe at 37 s); choice
  calibrated_score: 2.0         # calibrated: calibration sum of z^2 <= this (each of the 2 calibration
                                # claims within about one z); pre-registered (as in the first search)
  refine:                       # every calibrated reading's cell, re-run with fresh streams
    min_long_stays: 300         # tau_b to rest on >= this many stays >= analysis.tau_split_s ...
    max_rel_se_tau_b: 0.10      # ... or on se(tau_b) / tau_b <= this, at D_l = 0 and with D_l
    safety: 1.5                 # rods planned = (what the screening's rate of long stays says) x this; the
                                # second round's rods = (how far short the furthest-short evaluation is) x this
    min_lanes: 4
    max_lanes: 128              # a cell whose calibrated readings have almost no long stays gets this many
                                # (and a second round at most this many more: readings.refine_more_plan)
    shard_duration_s: 10000.0   # per rod, burn-in included
  runs:
    Pe: [6.5, 13.0, 30.0, 60.0, 120.0]   # Pe sweep for the Pe at which <tau> reaches 37 s: brackets 13 on
                                # both sides (a reading with <tau>(13) > 37 s crosses below 13)
    Pe_main: 13.0               # where <tau>, P(psi_c), P(tau) are compared; paper: Pe = 13
    circle_Pe: 9.5              # paper: circle simulations
    circle_v_r_mm_s: 1.25
    frames_s: 0.1               # frame interval (s) for steps finer than this ("every frame" sampling)
  # Calibration: the claims the paper itself used to set its model (Sec. IV B: Pe chosen so that
  # <tau_sim> matches the experiment's 37 +- 8 s).  Everything else is held out.
  calibration: [S_tau_pe13, S_pe_at_37s]
  validation: [S_tau_a_dl0, S_tau_b_dl0, S_tau_a_dl36, S_tau_b_dl36, S_psic_mean_dl0, S_psic_sd_dl0, S_psic_mean_dl36, S_psic_sd_dl36,
               S_psic_narrower_with_dl, S_tau_same_with_dl, S_short_mu1, S_short_mu2, S_short_sd1, S_short_sd2, S_long_mean, S_long_sd,
               S_circle_mean_psi_b, S_circle_below_psi_o, S_lenfluc_angle, S_entry_angle_tau, S_short_bisector_negligible]

