# *** APPROXIMATE VEHICLE *** Rejected take-off, lower branch (paper section 5.1.1, eq. 19) of the
# ERICA-LIKE tiltrotor (../vehicles/erica.yaml: ERICA's published mass, rotor diameter and blade
# count, everything else scaled from the XV-15 and the AW609; not the paper's FLIGHTLAB ERICA), for
# the comparison with the paper's 14.44 m (docs/maneuvers.md). Problem as rto_lower.yaml.
# DNAC: the nacelle tilt as a fifth control, as rto_lower_dnac.yaml (the conversion rate 7.5 deg/s,
# erica.yaml, bounds the nacelle rate).
name: erica_rto_lower_dnac
description: ERICA-like (approximate) with nacelle tilt (DNAC) as a control, one engine inoperative rejected take-off, lower branch (maximize H(0))
vehicle: ../vehicles/erica.yaml
# kappa_i = 1.10 for FM ~0.8 at this model's C_T 0.0176 (erica.yaml header, docs/rotor_aero.md).
induced_power_factor: 1.10
trim:
  speed_kt: 0
  nacelle_deg: 90
  reference_height_ft: 500
engine_failure:
  engine: right
  time_s: 0
  law: physical
  # The 30-s one-engine-inoperative rating (erica.yaml: AW609's 2,500 shp scaled, 3,595 shp), the
  # rating such engines carry for this case; momentum theory puts hover at 10,000 kg at 4,088 shp
  # for both engines (erica.yaml), so the live engine is 12 % short by that estimate; on this
  # model's own trim (3,674 hp at the rotors against 0.93 x 0.98 x 3,595 = 3,276 hp) it is
  # 10.8 % short, the figure docs/maneuvers.md uses. No
  # interconnect limit is published for ERICA (the XV-15 files use the takeoff rating because of
  # its 825-shp shaft).
  live_engine_rating: contingency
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
  # Rotor speed: the XV-15's limits in % (104 % overspeed, our 85 % floor), no ERICA limits being
  # published.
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
  # Fixed-step RK4, 4 ms (14.5 deg of azimuth at 606 rpm) instead of CVODE, as the XV-15 files: the
  # arc map is then smooth in its inputs and the forward differences are clean (CVODE's step-size
  # control left 1-10 % noise in them). 4 ms against 2 ms (the files' step until 2026-12-24) along
  # erica_rto_upper's 10-s guess, every arc: at most 5.4e-4 deg/s in q, 1.8e-4 deg in theta,
  # 5.2e-4 m in H, 9.1e-4 % in NR, 20 times under the 1e-2 constraint tolerance, for half the cost.
  # For the M = 1 blades only (M = 5 blades need <= 1 ms or CVODE). docs/maneuvers.md "Derivatives".
  fixed_step_s: 0.004
  fd_relative_step: 1.0e-6        # controls, T_f, H(0): step / typical value
  fd_state_relative_step: 1.0e-6  # arc start states
