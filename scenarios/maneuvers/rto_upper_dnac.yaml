# Rejected take-off, upper branch of the H-V diagram (paper section 5.1.2, eq. 20): the lowest
# initial height from which the aircraft, one engine failing at t = 0, lands safely (it dives to
# recover rotor speed and flares).
# Quantities are the time-history columns of `proprotor simulate` (<quantity>_<unit>), bounds in
# those units. Control limits are the full travel; rate weights are ours (the paper gives none).
name: rto_upper_dnac
description: XV-15 with nacelle tilt (DNAC) as a control, one engine inoperative rejected take-off, upper branch (minimize H(0))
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
  objective: minimize
  guess_m: 40
  lower_m: 3.5               # an hv sweep raises it to the lower branch at the speed (docs/maneuvers.md)
  upper_m: 300
final_time:
  guess_s: 10
  lower_s: 2
  upper_s: 30
# Guess: a stabilized pilot (scenarios/pilot_law.h) that holds the rotor speed with the
# collective, noses down 8 deg to gain speed, and flares over the last 3 s (rotor speed spent to
# 86 %, nose raised to +5 deg from the trim): worst terminal row q(T_f) 4.7 deg/s, V_Z(T_f)
# 4.25 m/s. Holding the trim controls: V_Z(T_f) 8.9 m/s, the attitude drifting (theta -8.4 deg),
# and in the first 15 iterations from it the barrier parameter grew to 10^3.7.
# DNAC: the nacelles tilted 10 deg forward (at the 7.5 deg/s conversion rate) and back over the
# flare, the nose lowered only 2 deg (the nacelle's moment pitches it further while it tilts):
# H(0) 42.02 m instead of 46.88 m, q(T_f) 4.06 deg/s (docs/maneuvers.md, "Initial guess"); started
# from a helicopter-mode point the rate-limited solve kept the nacelle within 88.7-90.5 deg.
guess:
  pilot: stabilized
  nacelle_change_deg: -10
  pitch_change_deg: -2
  flare_s: 3
  flare_NR_pct: 86
  flare_pitch_change_deg: 5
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
  # Pitch attitude within +-10 deg along the whole maneuver (our values): the paper's RTO upper
  # branch "reaches its lower bound" in mid-maneuver and its figures draw attitude bounds, but it
  # gives no values; +-10 deg is its CTO terminal window. Without it the helicopter mode noses
  # down to -13.7 deg (RTO upper) and -13.0 deg (CTO) and tilting the nacelles adds nothing
  # (docs/maneuvers.md, comparison table).
  # 16 samples per arc: the nose rides its -10 deg bound for seconds; between two samples it
  # dipped below it in the CSV by 0.037 deg with 4 (hover RTO upper, 1-s arcs), and with 8 it
  # rose 0.012 deg over +10 deg before touchdown; with 16 the hover RTO upper stopped acceptable
  # with every bound met in the CSV (tolerance 0.01 deg; docs/maneuvers.md).
  theta_deg: {lower: -10, upper: 10, samples_per_arc: 16}
discretization:
  arcs: 10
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
