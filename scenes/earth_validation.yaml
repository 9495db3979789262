# The paper's validation drop (Table 2): a full-scale lander of 3000 kg at 6.2 m/s, vertical, on
# Earth (g = 9.81 m/s^2), two-stage honeycomb buffers 50 kN / 90 kN (200 mm stroke). Experiment:
# largest single-leg force 80 kN, immersion depth 90 mm (the paper's simulation: 94 kN, 88 mm;
# EDEM with a rigid lander: 132 kN, 145 mm).
#
# Bed by Eq. 6: H = v^2/(2g) = 1.959 m, D = 0.8 sqrt(M H / 1000) = 1.940 m deep, 4.85 m + 2 D =
# 8.729 m square, about 218,000 spheres of R = 45 mm +-10 %. Make it once, then run (add --backend cuda
# for the GPU):
#   build/release/reference_cpu/regolith/touchdown_make_bed --lander-mass 3000 --landing-speed 6.2 \
#     --gravity 9.81 --footprint 4.85 --radius 0.0405 0.0495 --out beds --name earth_eq6
#   build/release/apps/touchdown run scenes/earth_validation.yaml --out runs/earth_validation
#
# Known limit (docs/verification/coupling.md, docs/landing.md): on the UNBONDED loose Table 1 soil
# the heavy pads punch through and the run stops with an overlap blow-up (at 0.042 s on small
# patches); the validation needs the bonded, calibrated soil another part of issue 8 is studying.
# The bed file is the place to swap it in (from_run keeps the bonds of a bonded bed).
schema_version: 1

materials:
  regolith:
    youngs_modulus: 4.88e7
    poisson_ratio: 0.3
    density: 1370
    restitution: 0.35
    friction: 0.44
  steel:
    youngs_modulus: 2.07e11
    poisson_ratio: 0.3
    density: 7860
    restitution: 0.1
    friction: 0.3

boxes:
  - name: bed
    lower: [-4.3645, -4.3645, -1.9395]
    upper: [4.3645, 4.3645, 3.0]
    material: steel
    open_top: true

particles:
  - from_run:
      file: ../beds/earth_eq6.h5
      frame: -1

gravity: [0.0, 0.0, -9.81]

time:
  end: 0.5                     # s; the drop is over well before (experiment: ~0.2 s)
  step_fraction_of_rayleigh: 0.05   # ~15 steps per 6.2 m/s impact contact

lander:
  mass: 3000                   # kg (Table 2)
  fidelity: rigid_with_buffers # rigid: the paper's EDEM comparison
  landing_speed: 6.2           # m/s (Table 2)
  landing_mode: 4-0
  clearance: 0.005
  footpad_material: steel
  soil_contact: {friction: 0.3, restitution: 0.1}
  # physics.md's 100 + 100 mm split. The test's own report (80 kN at most, 90 mm, second stage
  # idle) needs a first stage of at least 0.18 m (docs/validation.md, "Session 7: the first stage
  # the test needs"); the report's best rows use one 50 kN stage of 0.2 m:
  #   stages: [{crush_force: 50.0e3, crush_length: 0.2}]
  buffer:
    stages:
      - {crush_force: 50.0e3, crush_length: 0.1}
      - {crush_force: 90.0e3, crush_length: 0.1}

output:
  frame_interval: 0.01
  history_interval: 0.0005
