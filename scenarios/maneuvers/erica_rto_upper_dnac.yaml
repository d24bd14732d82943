# *** APPROXIMATE VEHICLE *** Rejected take-off, upper branch (paper section 5.1.2, eq. 20) of the
# ERICA-LIKE tiltrotor (../vehicles/erica.yaml: ERICA's published mass, rotor diameter and blade
# count, everything else scaled from the XV-15 and the AW609; not the paper's FLIGHTLAB ERICA), for
# the comparison with the paper's 42.1 m (docs/maneuvers.md). Problem as rto_upper.yaml.
# DNAC: the nacelle tilt as a fifth control, as rto_upper_dnac.yaml (the conversion rate 7.5 deg/s,
# erica.yaml, bounds the nacelle rate).
name: erica_rto_upper_dnac
description: ERICA-like (approximate) with nacelle tilt (DNAC) as a control, one engine inoperative rejected take-off, upper branch (minimize H(0))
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
  objective: minimize
  guess_m: 40
  lower_m: 3.5               # an hv sweep raises it to the lower branch at the speed (docs/maneuvers.md)
  upper_m: 300
final_time:
  guess_s: 10
  lower_s: 2
  upper_s: 30
# Guess: the stabilized pilot law of rto_upper_dnac.yaml (nacelles 10 deg forward at the conversion
# rate, nose down 2 deg, flare over the last 3 s).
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
  # Rotor speed: the XV-15's limits in % (104 % overspeed, our 85 % floor), no ERICA limits being
  # published.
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
  # Fixed-step RK4, 4 ms (14.5 deg of azimuth at 606 rpm) instead of CVODE, as the XV-15 files: the
  # arc map is then smooth in its inputs and the forward differences are clean (CVODE's step-size
  # control left 1-10 % noise in them). 4 ms against 2 ms (the files' step until 2026-12-24) along
  # erica_rto_upper's 10-s guess, every arc: at most 5.4e-4 deg/s in q, 1.8e-4 deg in theta,
  # 5.2e-4 m in H, 9.1e-4 % in NR, 20 times under the 1e-2 constraint tolerance, for half the cost.
  # For the M = 1 blades only (M = 5 blades need <= 1 ms or CVODE). docs/maneuvers.md "Derivatives".
  fixed_step_s: 0.004
  fd_relative_step: 1.0e-6        # controls, T_f, H(0): step / typical value
  fd_state_relative_step: 1.0e-6  # arc start states
