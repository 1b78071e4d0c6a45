# Every quantitative claim the paper makes about the SPR model and its kinematic model, with the
# metric of ours it is compared with and a tolerance with its reason.  Read by the scorecard target
# (replicate.scorecard) and by tests/test_paper_claims.py (one test per claim id).
#
# compare:  value      our 95 % CI against the band paper +- tolerance
#           below      our 95 % CI against the half-line below `reference` (or, with `reference_metric`,
#           above      the CI of the difference ours - reference metric against the half-line below/above 0)
#           same       the CI of the difference ours - reference metric against +- tolerance_rel x reference
#           qualitative  not comparable: the paper gives no number; our number is shown
# Verdict (replicate.scorecard.interval_verdict): reproduced when the CI lies wholly inside the band,
# not reproduced when wholly outside, inconclusive when it straddles an edge.  A comparison of two of
# our metrics states why their errors add in quadrature (`reference_independent`).
# class:    simulation (a result of the stochastic simulation), model_check (the stated law solved or
#           imposed by the kernel), symmetry_check (fixed for any mirror-symmetric simulation); a check
#           says why in `class_why`.  The headline counts simulation results only, a `twin_of` once.
# kind:     scale (times, speeds, Pe) and spread (the width of an angle's distribution: unchanged by the
#           mirror psi -> pi/2 - psi) may have the relative tolerance rel10 = 10 % of the paper's value, our
#           stated criterion for a stochastic simulation whose protocol the paper leaves open; an angle has
#           an absolute tolerance, the same for a claim and its mirror: angle_pi40 = 10 % of the corner's
#           half-angle pi/4 = 0.0785 rad (the rel10 criterion taken at the bisector, where the three
#           bisector claims had it before) or the precision of a quoted number; ordinal: a rank, a ratio or a
#           share.  Where the paper quotes +- (a spread or an experimental band) that is the tolerance.
# alternatives: metrics of the same quantity by the other analysis methods (fit methods); the scorecard
#           evaluates the claim with each and marks it METHOD-DEPENDENT where a verdict flips.
# expected: the verdict our default replication gives (checked by the tests as a strict xfail where
# it is "not reproduced" or "inconclusive", so a change that alters it is noticed); `measured` records what we saw.
claims:
  - id: K_psi_o
    description: stable boundary angle in the R = 20 mm circle, l_r = 15 mm (Eq. (8))
    class: model_check
    class_why: "acos(l_r / 2R) evaluated: the paper's Eq. (8), no simulation"
    kind: angle
    paper: 1.19
    unit: rad
    where: Sec. kinematic model, Fig. 4(d)
    target: fig4d
    metric: psi_o
    compare: value
    tolerance: 0.005
    tolerance_reason: the paper quotes 1.19 to two decimals (half a unit of the last digit)
    expected: reproduced
  - id: K_convergence
    description: psi_b(t) of Eq. (7) converges to psi_o from psi_b(0) = 0.01, 0.25, 0.5 psi_o
    class: model_check
    class_why: "Eq. (7) integrated: the noise-free law, not the stochastic model's result"
    kind: angle
    paper: 1.19
    unit: rad
    where: Fig. 4(d)
    target: fig4d
    metric: psi_b_final_min
    compare: value
    tolerance: 0.01
    tolerance_reason: two-decimal value plus the distance still left at t = 60 s (~2e-3 rad)
    expected: reproduced
  - id: K_vh_fit
    description: head speed along the wall v_h_par = v_h sin psi_b with v_h = v_r = 1.74 mm/s (Eq. (1); model)
    class: model_check
    class_why: "the sliding law v_h_par = v_r sin psi_b is what the kernel imposes at the wall"
    kind: scale
    paper: 1.74
    unit: mm/s
    where: Fig. 3(c), Eq. (1)
    target: fig3cd
    metric: v_h_fit
    compare: value
    tolerance: 0.174
    tolerance_reason: rel10 (no +- for the model's fit)
    expected: reproduced
  - id: K_vc_sin3
    description: centre speed along the wall v_c_par = v_r sin^3 psi_b with v_r = 1.74 mm/s (Eq. (6))
    class: model_check
    class_why: "the centre's sin^3 law follows from the imposed sliding law (Eq. (6))"
    kind: scale
    paper: 1.74
    unit: mm/s
    where: Fig. 3(d), Eq. (6)
    target: fig3cd
    metric: v_c_fit
    compare: value
    tolerance: 0.174
    tolerance_reason: rel10
    expected: reproduced
  - id: K_vh_step
    description: head speed along the wall v_h_par = v_h sin psi_b with v_h = v_r, from velocities between consecutive simulation steps (Eq. (1); model, at the step's own resolution)
    class: model_check
    class_why: "the sliding law the kernel imposes, measured where it acts (K_vh_fit takes the velocities over the analysis' sampling interval: a check of the sampling)"
    kind: scale
    paper: 1.74
    unit: mm/s
    where: Fig. 3(c), Eq. (1)
    target: fig3cd
    metric: v_h_fit_step
    compare: value
    tolerance: 0.174
    tolerance_reason: rel10 (as K_vh_fit)
    expected: reproduced
  - id: K_vc_step
    description: centre speed along the wall v_c_par = v_r sin^3 psi_b, from velocities between consecutive simulation steps (Eq. (6); model, at the step's own resolution)
    class: model_check
    class_why: "the centre's sin^3 law of the imposed sliding law, measured where it acts (K_vc_sin3: over the sampling interval)"
    kind: scale
    paper: 1.74
    unit: mm/s
    where: Fig. 3(d), Eq. (6)
    target: fig3cd
    metric: v_c_fit_step
    compare: value
    tolerance: 0.174
    tolerance_reason: rel10 (as K_vc_sin3)
    expected: reproduced
  - id: K_curves_bound_scatter
    description: Eq. (5) curves from each corner bound the psi_b(s) scatter of the head in contact
    class: model_check
    class_why: "Eq. (5) against the noise-free geometry of the wall contact"
    kind: ordinal
    paper: null
    unit: ""
    where: Fig. 3(b)
    target: fig3b
    metric: fraction_below_kinematic_curve
    compare: qualitative
    expected: not comparable
  - id: S_tau_pe13
    description: mean corner trapping time at Pe = 13 matches the experiment's 37 +- 8 s
    class: simulation
    kind: scale
    paper: 37.0
    unit: s
    where: Sec. IV B, Fig. 5
    target: fig5
    metric: mean_tau_Pe13
    compare: value
    tolerance: 8.0
    tolerance_reason: the paper's experimental deviation +- 8 s, the band it uses to pick Pe
    expected: not reproduced
  - id: S_pe_at_37s
    description: the Pe at which <tau_sim> reaches 37 s is about 13
    class: simulation
    kind: scale
    paper: 13.0
    unit: ""
    where: Sec. IV B, Fig. 5
    target: fig5
    metric: Pe_at_tau37
    compare: value
    tolerance: 1.3
    tolerance_reason: rel10 (the paper says Pe ~ 13)
    expected: not reproduced
  - id: S_tau_rises_with_pe
    description: <tau_sim> increases systematically with Pe (Pe = 200 above Pe = 1)
    class: simulation
    kind: scale
    paper: null
    reference_independent: "the Pe = 200 and Pe = 1 sweeps are separate runs with their own seeds"
    reference_metric: mean_tau_Pe1
    unit: s
    where: Fig. 5
    target: fig5
    metric: mean_tau_Pe200
    compare: above
    expected: reproduced
  - id: S_circle_mean_psi_b
    description: simulated mean boundary angle in the circle at R/l_r ~ 1.3, Pe = 9.5 is 0.6 +- 0.3 rad
    class: simulation
    kind: angle
    paper: 0.6
    unit: rad
    where: Sec. IV B, Fig. 4(e)
    target: fig4e
    metric: mean_abs_psi_b_R20
    compare: value
    tolerance: 0.3
    tolerance_reason: the paper's +- 0.3 rad
    expected: not reproduced
  - id: S_circle_below_psi_o
    description: the simulated mean boundary angle is systematically lower than psi_o = 1.19 rad
    class: simulation
    kind: angle
    paper: null
    reference: 1.186
    unit: rad
    where: Sec. IV B, Fig. 4(e)
    target: fig4e
    metric: mean_abs_psi_b_R20
    compare: below
    expected: reproduced
  - id: S_psic_mean_dl0
    description: P(psi_c) Gaussian fit mean, D_l = 0
    class: symmetry_check
    class_why: "the mean of P(psi_c) is pi/4 for any mirror-symmetric simulation of a 90 deg corner"
    kind: angle
    paper: 0.78
    unit: rad
    where: Fig. 9(b)
    target: fig9
    metric: psi_c_mean_Dl0
    alternatives: [psi_c_mean_lsq_Dl0]  # the same quantity by the other analysis methods
    compare: value
    tolerance: 0.0785
    tolerance_reason: angle_pi40 (an absolute tolerance, the same for this claim and its mirror image pi/2 - psi; the paper quotes no +-)
    expected: reproduced
  - id: S_psic_sd_dl0
    description: P(psi_c) Gaussian fit standard deviation, D_l = 0
    class: simulation
    kind: spread
    paper: 0.52
    unit: rad
    where: Fig. 9(b)
    target: fig9
    metric: psi_c_sd_Dl0
    alternatives: [psi_c_sd_lsq_Dl0]  # the same quantity by the other analysis methods
    compare: value
    tolerance: 0.052
    tolerance_reason: rel10
    expected: inconclusive
  - id: S_psic_mean_dl36
    description: P(psi_c) Gaussian fit mean, D_l = 3.6 mm^2/s
    class: symmetry_check
    class_why: "the mean of P(psi_c) is pi/4 for any mirror-symmetric simulation of a 90 deg corner"
    kind: angle
    paper: 0.78
    unit: rad
    where: Fig. 9(b), Sec. IV E
    target: fig9
    metric: psi_c_mean_Dl3.6
    alternatives: [psi_c_mean_lsq_Dl3.6]  # the same quantity by the other analysis methods
    compare: value
    tolerance: 0.0785
    tolerance_reason: angle_pi40 (an absolute tolerance, the same for this claim and its mirror image pi/2 - psi; the paper quotes no +-)
    expected: reproduced
  - id: S_psic_sd_dl36
    description: P(psi_c) Gaussian fit standard deviation, D_l = 3.6 mm^2/s
    class: simulation
    kind: spread
    paper: 0.44
    unit: rad
    where: Fig. 9(b), Sec. IV E
    target: fig9
    metric: psi_c_sd_Dl3.6
    alternatives: [psi_c_sd_lsq_Dl3.6]  # the same quantity by the other analysis methods
    compare: value
    tolerance: 0.044
    tolerance_reason: rel10
    expected: not reproduced
  - id: S_psic_narrower_with_dl
    description: length fluctuations narrow P(psi_c) (sd with D_l = 3.6 below sd with D_l = 0)
    class: simulation
    kind: spread
    paper: null
    reference_independent: "the D_l = 0 and D_l = 3.6 runs (fig9 roles rigid and fluct) are separate runs with their own seeds"
    reference_metric: psi_c_sd_Dl0
    unit: rad
    where: Sec. IV E
    target: fig9
    metric: psi_c_sd_Dl3.6
    compare: below
    expected: inconclusive
  - id: S_tau_a_dl0
    description: exponential mean of P(tau) over tau < 35 s, D_l = 0
    class: simulation
    kind: scale
    paper: 15.0
    unit: s
    where: Fig. 9(d)
    target: fig9
    metric: tau_a_Dl0
    alternatives: [tau_a_ml_Dl0, tau_a_loglinear_Dl0]  # the same quantity by the other analysis methods
    compare: value
    tolerance: 1.5
    tolerance_reason: rel10
    expected: not reproduced
  - id: S_tau_b_dl0
    description: exponential mean of P(tau) over tau >= 35 s, D_l = 0
    class: simulation
    kind: scale
    paper: 58.0
    unit: s
    where: Fig. 9(d)
    target: fig9
    metric: tau_b_Dl0
    alternatives: [tau_b_ml_Dl0, tau_b_loglinear_Dl0]  # the same quantity by the other analysis methods
    compare: value
    tolerance: 5.8
    tolerance_reason: rel10
    expected: not reproduced
  - id: S_tau_a_dl36
    description: exponential mean of P(tau) over tau < 35 s, D_l = 3.6 mm^2/s
    class: simulation
    kind: scale
    paper: 14.0
    unit: s
    where: Fig. 9(d)
    target: fig9
    metric: tau_a_Dl3.6
    alternatives: [tau_a_ml_Dl3.6, tau_a_loglinear_Dl3.6]  # the same quantity by the other analysis methods
    compare: value
    tolerance: 1.4
    tolerance_reason: rel10
    expected: not reproduced
  - id: S_tau_b_dl36
    description: exponential mean of P(tau) over tau >= 35 s, D_l = 3.6 mm^2/s
    class: simulation
    kind: scale
    paper: 56.0
    unit: s
    where: Fig. 9(d)
    target: fig9
    metric: tau_b_Dl3.6
    alternatives: [tau_b_ml_Dl3.6, tau_b_loglinear_Dl3.6]  # the same quantity by the other analysis methods
    compare: value
    tolerance: 5.6
    tolerance_reason: rel10
    expected: not reproduced
  - id: S_tau_same_with_dl
    description: length fluctuations have little effect on the mean escape time (<tau> with D_l = 3.6 equals <tau> with D_l = 0)
    class: simulation
    kind: scale
    paper: null
    reference_independent: "the D_l = 0 and D_l = 3.6 runs (fig9 roles rigid and fluct) are separate runs with their own seeds"
    reference_metric: mean_tau_Dl0
    unit: s
    where: Sec. IV E
    target: fig9
    metric: mean_tau_Dl3.6
    compare: same
    tolerance_rel: 0.1
    tolerance_reason: rel10 of the D_l = 0 value ("more or less overlap")
    expected: not reproduced
  - id: S_short_mu1
    description: short stays (tau < 35 s), two-normal fit, first mean
    class: simulation
    kind: angle
    paper: 0.18
    unit: rad
    where: Fig. 9(f)
    target: fig9
    metric: short_mu1
    compare: value
    tolerance: 0.0785
    tolerance_reason: angle_pi40 (an absolute tolerance, the same for this claim and its mirror image pi/2 - psi; the paper quotes no +-)
    expected: inconclusive
  - id: S_short_mu2
    description: short stays (tau < 35 s), two-normal fit, second mean
    class: simulation
    kind: angle
    twin_of: S_short_mu1  # mu2 = pi/2 - mu1 in a mirror-symmetric corner: counted once
    paper: 1.39
    unit: rad
    where: Fig. 9(f)
    target: fig9
    metric: short_mu2
    compare: value
    tolerance: 0.0785
    tolerance_reason: angle_pi40 (an absolute tolerance, the same for this claim and its mirror image pi/2 - psi; the paper quotes no +-)
    expected: inconclusive
  - id: S_short_sd1
    description: short stays, two-normal fit, first sd
    class: simulation
    kind: spread
    paper: 0.23
    unit: rad
    where: Fig. 9(f)
    target: fig9
    metric: short_sd1
    compare: value
    tolerance: 0.023
    tolerance_reason: rel10
    expected: not reproduced
  - id: S_short_sd2
    description: short stays, two-normal fit, second sd
    class: simulation
    kind: spread
    twin_of: S_short_sd1  # sd2 = sd1 in a mirror-symmetric corner: counted once
    paper: 0.23
    unit: rad
    where: Fig. 9(f)
    target: fig9
    metric: short_sd2
    compare: value
    tolerance: 0.023
    tolerance_reason: rel10
    expected: not reproduced
  - id: S_long_mean
    description: long stays (tau >= 35 s), normal fit mean
    class: symmetry_check
    class_why: "the mean of the long stays' psi_c is pi/4 for any mirror-symmetric simulation"
    kind: angle
    paper: 0.79
    unit: rad
    where: Fig. 9(f)
    target: fig9
    metric: long_mean
    compare: value
    tolerance: 0.0785
    tolerance_reason: angle_pi40 (an absolute tolerance, the same for this claim and its mirror image pi/2 - psi; the paper quotes no +-)
    expected: reproduced
  - id: S_long_sd
    description: long stays (tau >= 35 s), normal fit sd
    class: simulation
    kind: spread
    paper: 0.45
    unit: rad
    where: Fig. 9(f)
    target: fig9
    metric: long_sd
    compare: value
    tolerance: 0.045
    tolerance_reason: rel10
    expected: reproduced
  - id: S_entry_angle_tau
    description: stays that enter near the corner bisector last longer, those entering along a wall end quickly (Fig. 9(e))
    class: simulation
    kind: ordinal
    paper: null
    unit: ""
    where: Sec. entry angles, Fig. 9(e)
    target: fig9
    metric: tau_vs_entry_offset
    compare: below
    reference: 0.0
    tolerance_reason: the paper states a tendency, no number; our test is a rank correlation of tau with the entry angle's distance from pi/4 whose 95 % CI lies below 0
    expected: reproduced
  - id: S_short_bisector_negligible
    description: P(psi_c) of short stays (tau < 35 s) at psi_c = pi/4 is negligible, nearly zero (Fig. 9(f))
    class: simulation
    kind: ordinal
    paper: null
    unit: ""
    where: Sec. entry angles, Fig. 9(f) and its caption
    target: fig9
    metric: short_density_at_bisector
    compare: below
    reference: 0.1
    tolerance_reason: our reading of "negligible" -- below a tenth of the density a uniform law on [0, pi/2] would have there (the paper gives no number)
    expected: not reproduced
  - id: S_lenfluc_angle
    description: length fluctuations lower psi_b along the boundary ("increase the angle between the body and the boundary")
    class: simulation
    kind: angle
    paper: null
    reference: 0.0
    unit: rad
    where: Sec. IV E, Fig. 8(b,c)
    target: fig8
    metric: delta_mean_abs_psi_b
    compare: below
    expected: not reproduced
  - id: S_regimes_low_pe
    description: at Pe = 1 the rod neither follows the boundary nor is trapped (corner time share)
    class: simulation
    kind: ordinal
    paper: null
    unit: ""
    where: Fig. 7(c)
    target: fig7
    metric: corner_fraction_Pe1
    compare: qualitative
    expected: not comparable
  - id: S_regimes_high_pe
    description: "at high Pe the rod gets trapped indefinitely at a corner: mean corner stay at our Pe 200 (the paper's 'high Pe' is unstated) against its 10-min trajectory"
    class: simulation
    kind: scale
    paper: null
    unit: s
    where: Sec. IV C, Fig. 7(a)
    target: fig7
    metric: mean_tau_Pe200
    compare: above
    reference: 600.0
    tolerance_reason: "the paper says 'gets trapped indefinitely at the corner' (Fig. 7(a): 'permanently trapped') and gives neither a number nor the Pe of 'high'; our reading (issue 49, after a referee found the first one unfair): at our high Pe, 200, a corner stay outlasts the paper's 10-min trajectory on average, so <tau>'s 95 % CI lies wholly above 600 s; the paper's own Fig. 7(a) trajectory, one stay to the end, meets it.  <tau> rises with Pe (S_tau_rises_with_pe): a higher Pe lengthens it, so the verdict is one at Pe 200"
    expected: not reproduced
  - id: S_circle_follows_wall
    description: in the circle the rod moves along the boundary (time share with the head in contact)
    class: simulation
    kind: ordinal
    paper: null
    unit: ""
    where: Fig. 6(b)
    target: fig6b
    metric: contact_fraction
    compare: qualitative
    expected: not comparable
  - id: S_corner_localisation_lr2
    description: model analogue of Fig. 2(d) at l_r/l = 2 (head localised at corners)
    class: analogue
    class_why: "the paper's Fig. 2(d) is an experiment (worms in a square of a side half their length), which its simulations do not model: a 15 mm rod does not fit a 7.5 mm square, so our figure shrinks the square with the rod; a question we ask of the model, not a result of the paper's simulations (issue 49)"
    kind: ordinal
    paper: null
    unit: ""
    where: Fig. 2(d)
    target: fig2d
    metric: P_corner_lr_over_l2
    compare: qualitative
    expected: not comparable

# The conditions of the paper's simulations behind the claims of a target, per role of our runs
# (replicate.scorecard.unmet): a claim whose runs do not meet them (another chamber size, Pe or D_l set
# in config.yaml or a scenario) is not comparable, and the scorecard says why.  Keys: shape, size_mm (the
# square's side, the circle's radius: chambers: in config.yaml), Pe, D_l (mm^2/s).  A target not listed
# (the model checks fig3cd, fig4d and fig4e, and fig2d's own squares) has none.
conditions:
  fig3b: {run: {shape: square, size_mm: 40.0, Pe: 13.0, D_l: 0.0}}       # Fig. 3(b): the 40 mm square, Pe = 13
  fig5: {sweep: {shape: square, size_mm: 40.0}}                          # Fig. 5: the 40 mm square, Pe swept
  fig6b: {run: {shape: circle, size_mm: 20.0, Pe: 9.5, D_l: 0.0}}        # Sec. IV B: R = 2 cm, Pe = 9.5
  fig7: {trajectories: {shape: square, size_mm: 40.0}, sweep: {shape: square, size_mm: 40.0}}   # Fig. 7
  fig8:                                                                  # Fig. 8: Pe = 13, D_l = 0 and 3.6
    rigid: {shape: square, size_mm: 40.0, Pe: 13.0, D_l: 0.0}
    fluct: {shape: square, size_mm: 40.0, Pe: 13.0, D_l: 3.6}
  fig9:                                                                  # Fig. 9: as Fig. 8
    rigid: {shape: square, size_mm: 40.0, Pe: 13.0, D_l: 0.0}
    fluct: {shape: square, size_mm: 40.0, Pe: 13.0, D_l: 3.6}

# The experiment's numbers, shown as context (not claims about the model).
context:
  - {id: E_tau_mean, description: experimental mean corner trapping time, paper: 37.0, pm: 8.0, unit: s, where: Sec. IV B}
  - {id: E_psic_mean, description: "experimental P(psi_c): mean", paper: 0.84, unit: rad, where: Fig. 9(a)}
  - {id: E_psic_sd, description: "experimental P(psi_c): sd", paper: 0.34, unit: rad, where: Fig. 9(a)}
  - {id: E_tau_a, description: "experimental tau_a (P(tau), tau < 35 s)", paper: 16.0, unit: s, where: Fig. 9(c)}
  - {id: E_tau_b, description: "experimental tau_b (P(tau), tau >= 35 s)", paper: 38.0, unit: s, where: Fig. 9(c)}
  - {id: E_vh, description: experimental head speed from Eq. (1), paper: 1.74, unit: mm/s, where: Fig. 3(c)}
  - {id: E_circle_psi_b, description: experimental mean boundary angle in the circle, paper: 0.8, pm: 0.2, unit: rad, where: Fig. 4(e)}
  - {id: E_pe_worm, description: Peclet number of the worm v_h / (D_r^w l_e), paper: 6.0, unit: "", where: Sec. IV B}
  - {id: E_corner_88, description: head in the corners over 88 % of the time (one trajectory), paper: 0.88, unit: "", where: Fig. 2(c)}

# Beyond the paper: numbers the paper does not give (targets corner_angle and corner_escapes, issues 14
# and 28), shown in the
# scorecard's own section with our value and 95 % CI; no verdict (there is nothing to compare with).
beyond:
  - {id: B_tau_a60_pe13, description: "<tau> at a 60 deg corner (triangle, side 40 mm), Pe = 13", target: corner_angle, metric: mean_tau_a60_Pe13, unit: s}
  - {id: B_tau_a90_pe13, description: "<tau> at a 90 deg corner (the 40 mm square), Pe = 13", target: corner_angle, metric: mean_tau_a90_Pe13, unit: s}
  - {id: B_tau_a120_pe13, description: "<tau> at a 120 deg corner (hexagon), Pe = 13", target: corner_angle, metric: mean_tau_a120_Pe13, unit: s}
  - {id: B_tau_a150_pe13, description: "<tau> at a 150 deg corner (12-gon), Pe = 13", target: corner_angle, metric: mean_tau_a150_Pe13, unit: s}
  - {id: B_taub_a60_pe13, description: "long-stay decay time tau_b at 60 deg, Pe = 13", target: corner_angle, metric: tau_b_a60_Pe13, unit: s}
  - {id: B_taub_a90_pe13, description: "long-stay decay time tau_b at 90 deg, Pe = 13", target: corner_angle, metric: tau_b_a90_Pe13, unit: s}
  - {id: B_tau_a60_pe60, description: "<tau> at 60 deg, Pe = 60 (no stay ends: a lower bound)", target: corner_angle, metric: mean_tau_a60_Pe60, unit: s}
  - {id: B_psic_sd_a60_pe13, description: "sd of psi_c at 60 deg, Pe = 13", target: corner_angle, metric: psi_c_sd_a60_Pe13, unit: rad}
  - {id: B_psic_sd_a150_pe13, description: "sd of psi_c at 150 deg, Pe = 13", target: corner_angle, metric: psi_c_sd_a150_Pe13, unit: rad}
  - {id: B_tau_dt0, description: "<tau> at 90 deg, Pe = 13, D_t = 0 (rotational noise only)", target: corner_angle, metric: mean_tau_D_t0x, unit: s}
  - {id: B_tau_dt2, description: "<tau> at 90 deg, Pe = 13, D_t twice the default", target: corner_angle, metric: mean_tau_D_t2x, unit: s}
  - {id: B_tau_dr4, description: "<tau> at 90 deg, D_r four times the default at the default D_t", target: corner_angle, metric: mean_tau_D_r4x, unit: s}
  - {id: B_left_a60_dt0, description: "share of rods started at a 60 deg vertex with D_t = 0 that leave it within the run", target: corner_angle, metric: left_share_a60_Dt0, unit: ""}
  - {id: B_exit_a120_dt0, description: "mean first exit time from a 120 deg vertex with D_t = 0", target: corner_angle, metric: first_exit_a120_Dt0, unit: s}
  - {id: B_tau_apex95_pe13, description: "<tau> at a 95 deg corner (apex hexagon), Pe = 13", target: corner_angle, metric: mean_tau_apex95_Pe13, unit: s}
  - {id: B_tau_apex100_pe13, description: "<tau> at a 100 deg corner (apex hexagon), Pe = 13", target: corner_angle, metric: mean_tau_apex100_Pe13, unit: s}
  - {id: B_tau_apex105_pe13, description: "<tau> at a 105 deg corner (apex hexagon), Pe = 13", target: corner_angle, metric: mean_tau_apex105_Pe13, unit: s}
  - {id: B_tau_a90_pe200, description: "<tau> at 90 deg (the square), Pe = 200", target: corner_angle, metric: mean_tau_a90_Pe200, unit: s}
  - {id: B_tau_apex95_pe200, description: "<tau> at 95 deg (apex hexagon), Pe = 200", target: corner_angle, metric: mean_tau_apex95_Pe200, unit: s}
  - {id: B_width_pe13, description: "20-80 % width of the fall of <tau> between 90 and 108 deg (apex hexagons), Pe = 13", target: corner_angle, metric: transition_width_Pe13, unit: deg}
  - {id: B_width_pe60, description: "20-80 % width of the fall of <tau> between 90 and 108 deg (apex hexagons), Pe = 60", target: corner_angle, metric: transition_width_Pe60, unit: deg}
  - {id: B_width_pe200, description: "20-80 % width of the fall of <tau> between 90 and 108 deg (apex hexagons), Pe = 200", target: corner_angle, metric: transition_width_Pe200, unit: deg}
  - {id: B_trap_a90_pe60, description: "trapping probability (stays >= 35 s) at 90 deg, Pe = 60", target: corner_angle, metric: trapped_share_a90_Pe60, unit: ""}
  - {id: B_incone_a90_pe60, description: "share of arrivals with the heading in the holding cone at 90 deg, Pe = 60", target: corner_angle, metric: arrival_in_cone_share_a90_Pe60, unit: ""}
  - {id: B_incone_apex95_pe60, description: "share of arrivals with the heading in the holding cone at 95 deg, Pe = 60", target: corner_angle, metric: arrival_in_cone_share_apex95_Pe60, unit: ""}
  - {id: B_trapin_a90_pe60, description: "trapping probability of arrivals in the holding cone, 90 deg, Pe = 60", target: corner_angle, metric: trapped_share_in_cone_a90_Pe60, unit: ""}
  - {id: B_trapout_a90_pe60, description: "trapping probability of arrivals outside the holding cone, 90 deg, Pe = 60", target: corner_angle, metric: trapped_share_out_cone_a90_Pe60, unit: ""}
  - {id: B_explained_apex105_pe60, description: "share of the fall of the trapping probability from 90 to 105 deg that the arrival heading explains, Pe = 60", target: corner_angle, metric: arrival_explained_apex105_Pe60, unit: ""}
  - {id: B_explained_a108_pe13, description: "share of the fall of the trapping probability from 90 to 108 deg that the arrival heading explains, Pe = 13", target: corner_angle, metric: arrival_explained_a108_Pe13, unit: ""}
  - {id: B_vertexD_a90_dt0, description: "heading diffusion at the 90 deg vertex over D_r, D_t = 0", target: corner_angle, metric: vertex_heading_D_over_D_r_a90_Dt0, unit: ""}
  - {id: B_vertexD_a90_dt1, description: "heading diffusion at the 90 deg vertex over D_r, default D_t", target: corner_angle, metric: vertex_heading_D_over_D_r_a90_Dt1x, unit: ""}
  - {id: B_escape_default, description: "mean escape time from the 90 deg vertex, default D_t, rule and dt", target: corner_escapes, metric: escape_mean_default_Dt, unit: s}
  - {id: B_escape_slide_excess_excess, description: "mean escape time from the 90 deg vertex with D_t = 0 at dt -> 0, slide excess / excess", target: corner_escapes, metric: escape_mean_slide_excess_excess_dt0, unit: s}
  - {id: B_escape_slide_excess_zero_normal_vertex, description: "mean escape time from the 90 deg vertex with D_t = 0 at dt -> 0, slide excess / zero normal vertex", target: corner_escapes, metric: escape_mean_slide_excess_zero_normal_vertex_dt0, unit: s}
  - {id: B_escape_slide_excess_zero_normal_per_wall, description: "mean escape time from the 90 deg vertex with D_t = 0 at dt -> 0, slide excess / zero normal per wall", target: corner_escapes, metric: escape_mean_slide_excess_zero_normal_per_wall_dt0, unit: s}
  - {id: B_escape_slide_all_excess, description: "mean escape time from the 90 deg vertex with D_t = 0 at dt -> 0, slide all / excess", target: corner_escapes, metric: escape_mean_slide_all_excess_dt0, unit: s}
  - {id: B_escape_slide_all_zero_normal_vertex, description: "mean escape time from the 90 deg vertex with D_t = 0 at dt -> 0, slide all / zero normal vertex", target: corner_escapes, metric: escape_mean_slide_all_zero_normal_vertex_dt0, unit: s}
  - {id: B_escape_slide_all_zero_normal_per_wall, description: "mean escape time from the 90 deg vertex with D_t = 0 at dt -> 0, slide all / zero normal per wall", target: corner_escapes, metric: escape_mean_slide_all_zero_normal_per_wall_dt0, unit: s}
  - {id: B_escape_project_excess, description: "mean escape time from the 90 deg vertex with D_t = 0 at dt -> 0, project / excess", target: corner_escapes, metric: escape_mean_project_excess_dt0, unit: s}
  - {id: B_escape_project_zero_normal_vertex, description: "mean escape time from the 90 deg vertex with D_t = 0 at dt -> 0, project / zero normal vertex", target: corner_escapes, metric: escape_mean_project_zero_normal_vertex_dt0, unit: s}
  - {id: B_escape_project_zero_normal_per_wall, description: "mean escape time from the 90 deg vertex with D_t = 0 at dt -> 0, project / zero normal per wall", target: corner_escapes, metric: escape_mean_project_zero_normal_per_wall_dt0, unit: s}

# The paper's published numbering, counted once from its LaTeX source (revtex4-2, aps/pre): sections
# I-V with subsections A, B, ...; equations numbered in order of their equation/align environments
# (eq. 3 and 4 have no label).  Code, captions, claims and config comments cite these numbers; the
# LaTeX label is only the key here.  tests/test_paper_numbering.py checks that no label is cited and,
# where the source is at hand (../shared/paper/), recounts the numbers.
numbering:
  equations: {linear_eqn: 1, vs: 2, psib: 5, v_c: 6, psit: 7, Stable angle: 8}
  sections: {boundaryinter: III A, simmodel: IV B, lenfluc: IV E}
