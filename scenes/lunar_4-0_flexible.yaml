# The paper's full lunar scene (mode 4-0) at the flexible level: scenes/lunar_4-0.yaml (1000 kg at
# 4 m/s, g = 1.63 m/s^2, 1.0 s, the Eq. 6 bed of beds/lunar_eq6.h5) with the lander's FEM structure
# in the loop (cabin skin and footpad dishes as shells, upper legs with the secondary struts and
# lower cylinders as beams: 4052 elements on 13 bodies, docs/theory/lander.md), advanced at the DEM
# step as the paper does. Set lander.multi_rate_steps: 2 for the asynchronous step (above 2 is refused at this level: docs/landing.md).
# Run on a GPU with cuda/scripts/paper_scene.sh scenes/lunar_4-0_flexible.yaml; what it costs and
# changes against the buffered level: docs/landing.md, "Fidelity levels".
schema_version: 1

materials:
  regolith:                    # Table 1 (Poisson 0.3: not in the paper); name as make_bed saves it
    youngs_modulus: 4.88e7
    poisson_ratio: 0.3
    density: 1370
    restitution: 0.35
    friction: 0.44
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
  fidelity: flexible
  landing_speed: 4.0
  slope_angle: 0               # deg; 4-0 is the level landing
  landing_mode: 4-0
  attitude: {axis: [1, 0, 0], angle: 0}   # deg, from the true vertical (a scene parameter)
  clearance: 0.005
  footpad_material: steel
  soil_contact: {friction: 0.3, restitution: 0.1}
  buffer:
    stages:
      - {crush_force: 50.0e3, crush_length: 0.1}
      - {crush_force: 90.0e3, crush_length: 0.1}

output:
  frame_interval: 0.05
  history_interval: 0.001
