# Rejected take-off, lower branch of the H-V diagram (paper section 5.1.1, eq. 19): the highest
# initial height from which the aircraft, one engine failing at t = 0, lands safely.
# Quantities are the time-history columns of `proprotor simulate` (<quantity>_<unit>), bounds in
# those units. Control limits are the full travel; rate weights are ours (the paper gives none).
name: rto_lower_dnac
description: XV-15 with nacelle tilt (DNAC) as a control, one engine inoperative rejected take-off, lower branch (maximize H(0))
vehicle: ../vehicles/xv15.yaml
# Induced power: kappa_i = 1.09 makes the uniform-inflow rotor reproduce the XV-15's measured
# hover figure of merit, 0.787 (../shared/data/xv15.md): `proprotor rotor scenarios/vehicles/xv15.yaml
# --rotor right --rpm 589 --collective-deg 10.5 --climb-mps 0 --edgewise-mps 0
# --induced-power-factor 1.09` gives FM 0.784 at C_T 0.0098 (0.845 with kappa_i = 1). With
# kappa_i = 1 this model is only 1 % short of hovering on one engine at 13,000 lb (rotor power
# 1,660 hp required, 0.93 x 0.98 x 1,802 shp = 1,642 hp from the contingency rating) and the
# avoid region nearly vanishes; TM-81244: the XV-15 cannot hover on one engine at 13,000 lb.
induced_power_factor: 1.09
trim:
  speed_kt: 0               # initial forward speed (hv sweeps replace it)
  nacelle_deg: 90
  reference_height_ft: 500  # the trim is computed out of ground effect
engine_failure:
  engine: right
  time_s: 0
  law: physical             # paper eq. 18, physical form (docs/trim_simulation.md)
  # T2 of eq. 18. The interconnect shaft is limited to 825 shp (TM X-62407, ../shared/data/xv15.md),
  # so with thrust kept symmetric the live engine can deliver at most 2 x 825 = 1,650 shp; the
  # 2-min contingency rating (1,802 shp) cannot be used in full. The 10-min takeoff rating,
  # 1,550 shp, is the rating below that limit: 0.93 x 0.98 x 1,550 = 1,413 hp at the rotors,
  # 21 % short of the 1,780 hp hover. (With the contingency rating the deficit is 8 %, the
  # steady one-engine descent is slow enough to land from any height, and the hover RTO lower
  # branch has no maximum: H(0) rises until T_f reaches its bound.)
  live_engine_rating: takeoff
initial_height:
  objective: maximize
  guess_m: 15
  lower_m: 3.5
  upper_m: 60
final_time:
  guess_s: 5
  lower_s: 1.5
  upper_s: 15
controls:
  collective:   {lower_pct: 0, upper_pct: 100, rate_weight: 1.0}
  longitudinal: {lower_pct: -100, upper_pct: 100, rate_weight: 1.0}
  lateral:      {lower_pct: -100, upper_pct: 100, rate_weight: 1.0}
  pedal:        {lower_pct: -100, upper_pct: 100, rate_weight: 1.0}
  nacelle:      {lower_deg: 60, upper_deg: 95, rate_weight: 1.0}   # DNAC: nacelle tilt as a control (rad/s rates)
terminal:                   # paper: H = 3.5 m, p = q = r = 0, 0 <= VZ <= 2.5 m/s, -1 <= theta <= 10 deg
  # The rates are means over the last rotor revolution (8 samples), without the rotor's
  # N/rev vibration: at 20 kt q ripples by 0.056 deg/s and the shaft speed by 0.06 rad/s (2/rev,
  # the Hooke's-joint gimbal), above the 0.01 tolerance (docs/maneuvers.md).
  H_m: {value: 3.5}
  p_degps: {value: 0, mean_revolutions: 1}
  q_degps: {value: 0, mean_revolutions: 1}
  r_degps: {value: 0, mean_revolutions: 1}
  VZ_mps: {lower: 0, upper: 2.5}
  theta_deg: {lower: -1, upper: 10}
path:
  # Rotor speed: 625 rpm overspeed limit (104 % of 601 rpm, TM X-62407 via ../shared/data/xv15.md);
  # the 85 % floor is our estimate (no published transient limit found).
  NR_pct: {lower: 85, upper: 104, samples_per_arc: 4}
  # Not below the touchdown height (the terminal H) before T_f: with H >= 0 the hover RTO upper
  # DNAC optimum sank to 2.54 m and climbed back to 3.5 m at 13.8 m/s, a fly-through, not a
  # landing. The sample at T_f is the terminal row's (not a second row); the hover RTO lower solves with it
  # (12.14 m, acceptable; docs/maneuvers.md).
  H_m: {lower: 3.5, samples_per_arc: 4}
  # Pitch attitude within +-10 deg along the whole maneuver, as the RTO upper and CTO files (our
  # values; the paper's figure 5 draws attitude bounds for this branch but gives none). Without it
  # the 10-kt point dived to -30 deg, reached 17.5 m/s and landed running at 16.4 m/s from 32.5 m
  # (time limit; hover: 12.14 m), a fly-away, not a rejected take-off; the hover optimum stays
  # within -0.3..2.3 deg, so the bound leaves it as it is. 16 samples per arc (rto_upper.yaml).
  theta_deg: {lower: -10, upper: 10, samples_per_arc: 16}
  # The lower branch lands without gaining speed: horizontal ground speed, in any direction, at
  # most 0.5 m/s (1 kt) above the trim's along the whole maneuver (from_initial: offsets from the
  # value at t = 0; our bound, the paper states none). Without it the 10-kt maximization crossed
  # the avoid region to the upper branch's dive and landed from the H(0) box bound, 60 m, at up to
  # 14.2 m/s (acceptable; hover 12.14 m): every height above the upper branch is landable too, so
  # H(0) has no maximum there. With the forward speed U alone bounded (until 2026-12-24) the
  # ERICA-like hover point escaped backwards instead: 33.71 m and rising, landing at 7.75 m/s
  # rearward (docs/maneuvers.md).
  ground_speed_mps: {upper: 0.5, from_initial: true, samples_per_arc: 4}
discretization:
  arcs: 8
  knots_per_arc: 3
  method: dsms
solver:
  max_iterations: 200
  tolerance: 1.0e-5
  # 1e-2 in each quantity's unit: above the model's own blade-passage ripple, which the terminal
  # and gluing rows see and whose phase turns with T_f (trimmed hover: q 5.7e-3 deg/s, rotor speed
  # 1.9e-3 rad/s peak to peak); with 1e-3 the cold hover RTO lower had not stopped at 53 iterations (1e-2: 46).
  # Dense BFGS: Ipopt's 6-pair L-BFGS never settled (docs/maneuvers.md, "What limited").
  constraint_tolerance: 1.0e-2
  hessian: bfgs
  max_wall_time_s: 3600
integrator:
  # Fixed-step RK4, 4 ms (14 deg of azimuth at 589 rpm) instead of CVODE: the arc map is then
  # smooth in its inputs and the forward differences are clean (CVODE's step-size control left
  # 1-10 % noise in them). Error 4.7e-5 relative over a 1-s arc against CVODE at 1e-11 (2 ms:
  # 3.0e-6); the hover RTO lower ends 3 mm from the 2-ms result at half the cost per iteration.
  # For the M = 1 blades only (flap 12.8 Hz, lag 13.7 Hz: |lambda h| <= 0.35); M = 5 blades need
  # <= 1 ms or CVODE. docs/maneuvers.md "Derivatives".
  fixed_step_s: 0.004
  fd_relative_step: 1.0e-6        # controls, T_f, H(0): step / typical value
  fd_state_relative_step: 1.0e-6  # arc start states
