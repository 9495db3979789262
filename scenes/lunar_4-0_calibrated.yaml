# The paper's lunar 4-0 landing (scenes/lunar_4-0.yaml: 1000 kg, 4 m/s, g = 1.63 m/s^2, 1.0 s,
# buffered lander, the Eq. 6 bed beds/lunar_eq6.h5: 8.395 x 8.395 x 1.772 m, ~188,000 spheres) with
# the soil calibrated against the TJ-1 simulant (internal friction angle 47.6 deg; Jiang, Li & Sun
# 2012): the spheres get rolling resistance (constant directional torque, material key
# rolling_friction) from the triaxial calibration (docs/verification/soil_calibration.md).
# docs/validation.md, "Session 5"; docs/landing.md.
#
# THE VALUE: the one line tagged CALIBRATED_MU_R below. 0.3 is PROVISIONAL (not the calibration's
# result); replace it there, or run on the GPU with
#   MU_R=<value> BUILD=build/dev cuda/scripts/paper_scene.sh scenes/lunar_4-0_calibrated.yaml
# which writes scenes/lunar_4-0_calibrated_mu<value>.yaml with that line substituted and runs it
# (the script refuses a scene with this tag when MU_R is not given).
#
# The law is the constant directional torque (the default; the CUDA backend has only this one).
# The calibration (docs/verification/soil_calibration.md) found that no mu_r reaches 47.6 deg: the
# constant-torque law lowers phi; the elastic-plastic law gives ~34 deg at mu_r = 0.6 (CPU only).
# A calibration made with the elastic-plastic rolling spring would add `rolling_model:
# elastic_plastic` beside the tagged line (CPU reference only; the CUDA backend refuses it).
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
    rolling_friction: 0.3        # CALIBRATED_MU_R (provisional 0.3: replace with the calibrated mu_r)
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
