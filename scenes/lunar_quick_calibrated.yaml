# The quick lunar 4-0 landing (scenes/lunar_quick.yaml: 1000 kg, 4 m/s, g = 1.63 m/s^2, buffered,
# 0.6 s, the ~43,000-sphere unbonded bed of runs/lunar_quick_bed) with the soil calibrated against
# the TJ-1 simulant (internal friction angle 47.6 deg; Jiang, Li & Sun 2012): the spheres get rolling
# resistance (the elastic-plastic rolling law, material keys rolling_friction and rolling_model) whose value comes from the
# triaxial calibration of docs/verification/soil_calibration.md. docs/validation.md, "Session 5".
#
# THE VALUE: the line tagged CALIBRATED_MU_R below, mu_r = 0.5 with rolling_model elastic_plastic:
# the triaxial calibration's value (docs/verification/soil_calibration.md sections 6 and 9:
# phi_peak 33-35 deg at 25 kPa; 47.6 deg is out of reach of spheres with rolling resistance, and
# the constant-torque law lowers phi, so it is not used). This soil is "TJ-1 as far as spheres
# go", 13-15 deg short of it. Results: docs/validation.md, "Session 5 results".
#   build/release/apps/touchdown run scenes/lunar_quick_calibrated.yaml --out runs/lunar_quick_calibrated   (CPU reference)
#
# Choices (docs/validation.md, "Session 5"): the bed is the existing one, deposited WITHOUT rolling
# resistance (the constant-torque model has no static rest state, so a deposition with it need not
# meet the settle criterion); rolling resistance is switched on for the landing, so the packing
# (porosity ~0.42) is the mu_r = 0 bed's. The lander-soil pair keeps the paper's Table 3 values
# (mu_s = 0.3, e_s = 0.1) and gets NO rolling resistance (rolling_friction: 0 in soil_contact; else
# the pair would take the mean of the two materials, mu_r / 2); the box walls share the steel
# material and so the same pair.
#   build/release/apps/touchdown run scenes/lunar_quick_bed.yaml --out runs/lunar_quick_bed   # if missing
#   build/release/apps/touchdown run scenes/lunar_quick_calibrated.yaml --out runs/lunar_quick_calibrated
schema_version: 1

materials:
  regolith:                    # Ji & Liang 2021, Table 1 (Poisson 0.3: not in the paper)
    youngs_modulus: 4.88e7
    poisson_ratio: 0.3
    density: 1370
    restitution: 0.35
    friction: 0.44
    rolling_friction: 0.5        # CALIBRATED_MU_R (docs/verification/soil_calibration.md)
    rolling_model: elastic_plastic
  steel:                       # Table 3; the footpads and the box
    youngs_modulus: 2.07e11
    poisson_ratio: 0.3
    density: 7860
    restitution: 0.1
    friction: 0.3

boxes:
  - name: bin
    lower: [-2.7, -2.7, 0.0]
    upper: [2.7, 2.7, 3.0]
    material: steel
    open_top: true

particles:
  - from_run:                  # the settled bed of stage 1, at rest
      file: ../runs/lunar_quick_bed/lunar_quick_bed.h5
      frame: -1

gravity: [0.0, 0.0, -1.63]

time:
  end: 0.6                     # s; the paper's landing lasts about 0.6 s
  # 0.05 of the Rayleigh step: ~15 steps per 4 m/s impact contact; at 0.2 the coupled energy
  # closes only to 3e-2 (docs/verification/coupling.md), at 0.05 to ~4e-5.
  step_fraction_of_rayleigh: 0.05

lander:
  mass: 1000                   # kg (Table 3)
  fidelity: rigid_with_buffers
  landing_speed: 4.0           # m/s, vertical
  landing_mode: 4-0            # all four legs at once (level ground)
  clearance: 0.005             # m, lowest footpad point above the highest sphere
  footpad_material: steel
  soil_contact: {friction: 0.3, restitution: 0.1, rolling_friction: 0}   # Table 3; no rolling resistance on the pads
  buffer:                      # the paper's two-stage honeycomb (Table 2 text)
    stages:
      - {crush_force: 50.0e3, crush_length: 0.1}
      - {crush_force: 90.0e3, crush_length: 0.1}

output:
  frame_interval: 0.02
  history_interval: 0.001
