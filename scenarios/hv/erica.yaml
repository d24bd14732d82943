# *** APPROXIMATE VEHICLE *** Height-Velocity diagram of the ERICA-LIKE tiltrotor
# (../vehicles/erica.yaml: ERICA's published mass, rotor diameter and blade count, everything else
# scaled from the XV-15 and the AW609; not the paper's FLIGHTLAB ERICA), for the comparison with the
# paper's figures 3-4 (docs/maneuvers.md). The same sweep as xv15.yaml on the erica_*.yaml
# maneuvers (live engine at its 30-s OEI rating). `proprotor hv scenarios/hv/erica.yaml`
# (resumable: rerun to continue). No ERICA-like point has converged yet: the hover ones ran
# 0.5-3 h on one thread and stopped at their limits (docs/maneuvers.md, comparison table).
name: erica
description: ERICA-like (approximate) one-engine-inoperative H-V diagram, helicopter mode and DNAC
speeds_kt: [0, 10, 20, 30, 40, 50, 60, 70]
parallel_chains: 2
modes:
  helicopter:
    rto_lower: ../maneuvers/erica_rto_lower.yaml
    rto_upper: ../maneuvers/erica_rto_upper.yaml
    cto: ../maneuvers/erica_cto.yaml
  dnac:
    rto_lower: ../maneuvers/erica_rto_lower_dnac.yaml
    rto_upper: ../maneuvers/erica_rto_upper_dnac.yaml
    cto: ../maneuvers/erica_cto_dnac.yaml
