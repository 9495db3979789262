# The paper's lunar 4-0 landing (scenes/lunar_4-0.yaml: 1000 kg, 4 m/s, g = 1.63 m/s^2, 1.0 s,
# buffered lander, the Eq. 6 bed beds/lunar_eq6.h5: 8.395 x 8.395 x 1.772 m, ~188,000 spheres) with
# the soil calibrated against the TJ-1 simulant (internal friction angle 47.6 deg; Jiang, Li & Sun
# 2012): the spheres get rolling resistance (the elastic-plastic rolling law, material keys
# rolling_friction and rolling_model) from the triaxial calibration (docs/verification/soil_calibration.md).
# docs/validation.md, "Session 5"; docs/landing.md.
#
# THE VALUE: the line tagged CALIBRATED_MU_R below, mu_r = 0.5 with rolling_model elastic_plastic:
# the triaxial calibration's value (docs/verification/soil_calibration.md sections 6 and 9:
# phi_peak 33-35 deg at 25 kPa; 47.6 deg is out of reach of spheres with rolling resistance, and
# the constant-torque law lowers phi, so it is not used). This soil is "TJ-1 as far as spheres
# go", 13-15 deg short of it. Results: docs/validation.md, "Session 5 results".
# On the GPU: paper_scene.sh (MU_R substituted in the tagged line); the CUDA backend runs the
# elastic-plastic law with its per-contact rolling history since the session-6 commit baf3bb1
# (bitwise the CPU reference's in double; the lander-soil and wall pairs have no rolling friction,
# so no mesh or capsule pair is refused). On the CPU reference: touchdown run ... --backend cpu
# (about 3e9 particle-steps, hours on a few cores).
#
# Choices (docs/validation.md, "Session 5"): the bed is the one paper_scene.sh makes, deposited
# WITHOUT rolling resistance (the constant-torque model has no static rest state, so a deposition
# with it need not meet the settle criterion); rolling resistance is switched on for the landing, so
# the packing (porosity 0.417) is the mu_r = 0 bed's. The lander-soil pair keeps the paper's
# Table 3 values (mu_s = 0.3, e_s = 0.1) and gets NO rolling resistance (rolling_friction: 0 in
# soil_contact; else it would be the mean of the two materials, mu_r / 2); the box walls share the
# steel material and so the same pair.
schema_version: 1

materials:
  regolith:                    # Table 1 (Poisson 0.3: not in the paper); name as make_bed saves it
    youngs_modulus: 4.88e7
    poisson_ratio: 0.3
    density: 1370
    restitution: 0.35
    friction: 0.44
    rolling_friction: 0.5        # CALIBRATED_MU_R (docs/verification/soil_calibration.md)
    rolling_model: elastic_plastic
  steel:                       # Table 3
    youngs_modulus: 2.07e11
    poisson_ratio: 0.3
    density: 7860
    restitution: 0.1
    friction: 0.3

boxes:
  - name: bed                  # the Eq. 6 region (surface at z = 0, floor at -D)
    lower: [-4.1973, -4.1973, -1.7723]
    upper: [4.1973, 4.1973, 3.0]
    material: steel
    open_top: true

particles:
  - from_run:
      file: ../beds/lunar_eq6.h5
      frame: -1

gravity: [0.0, 0.0, -1.63]

time:
  end: 1.0
  step_fraction_of_rayleigh: 0.05   # ~15 steps per 4 m/s impact contact (lunar_quick.yaml)

lander:
  mass: 1000
  fidelity: rigid_with_buffers
  landing_speed: 4.0
  slope_angle: 0               # deg; 4-0 is the level landing
  landing_mode: 4-0
  attitude: {axis: [1, 0, 0], angle: 0}   # deg, from the true vertical (a scene parameter)
  clearance: 0.005
  footpad_material: steel
  soil_contact: {friction: 0.3, restitution: 0.1, rolling_friction: 0}   # Table 3; no rolling resistance on the pads
  buffer:
    stages:
      - {crush_force: 50.0e3, crush_length: 0.1}
      - {crush_force: 90.0e3, crush_length: 0.1}

output:
  frame_interval: 0.05
  history_interval: 0.001
