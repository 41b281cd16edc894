# A crossing intruder on a climbing helix, calm air (run 1189 of scenarios/campaigns/encounters.yaml, its third
# obstacle left out): the first obstacle crosses from the front left at 18.8 m/s, climbing. Before the energy
# hold (docs/fixedwing.md F9) fixedwing climbed over it on the tracker's idle thrust, the speed fell from 25.7 to
# 13.4 m/s, the rows went infeasible and the aircraft hit it (-1.6 m). guidance.fixedwing.hold_energy: false
# flies that version again.
#   safewing run scenarios/jsbsim/encounter_crossing_climb.yaml
name: jsbsim_encounter_crossing_climb
description: "fixedwing on JSBSim: a climbing crossing intruder on a helix, calm air (encounter run 1189)"
extends: case3_calm.yaml
duration_s: 40
seed: 2126239572  # the campaign run's: its sensor noise
initial: {pos_m: [0.0, 0.0, 150.0]}
trajectory: {kind: helix, radius_m: 100.0, omega_radps: 0.2, climb_rate_mps: 1.0, center_m: [0.0, 100.0, 150.0],
             phase_rad: -1.5707963267948966}
guidance:
  ppf: {t_f_s: 5.0}
obstacles:
  - {"radius_m": 10.0, "encounter": {"t_s": 23.482, "bearing_deg": 62.791, "elevation_deg": -16.43, "speed_mps": 18.787, "offset_m": [-9.779, -6.462]}}
  - {"radius_m": 10.0, "encounter": {"t_s": 35.0, "bearing_deg": 74.599, "elevation_deg": -37.352, "speed_mps": 10.028, "offset_m": [-4.929, 2.396]}}
