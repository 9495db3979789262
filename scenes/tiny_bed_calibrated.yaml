# Does a bed of the calibrated soil come to rest? (docs/validation.md, "Session 5": the deposition
# choice.) 1500 spheres of the Table 1 soil (R = 45 mm +-10 %, the drop beds' spheres) rained into a
# 1.2 m x 1.2 m box under the drop's g = 9.81 m/s^2 at 0.2 of the Rayleigh step (the drop driver's
# deposition step), with the sphere-sphere and sphere-wall rolling resistance of the calibrated soil
# (the line tagged CALIBRATED_MU_R; the drop driver's walls are of the soil's material, so the
# sphere-wall pair has the same mu_r). Read the history's kinetic energy against the drop driver's
# settle criterion, KE < tolerance x M g d_max at two checks 0.01 s apart (M g d_max = 1500 spheres'
# weight x 0.099 m = 777 J here), and the final frame's porosity; the same scene with
# rolling_friction 0 is the control:
#   build/calsoil/apps/touchdown run scenes/tiny_bed_calibrated.yaml --threads 1 --out /tmp/tiny_mu
#   sed "s/rolling_friction: 0.3 /rolling_friction: 0.0 /" scenes/tiny_bed_calibrated.yaml > /tmp/tiny_bed_calibrated_mu0.yaml
#   (then run that copy the same way: its material names and box are this file's)
#   python3 validation/settle_check.py /tmp/tiny_mu/tiny_bed_calibrated
schema_version: 1

materials:
  regolith:                    # Table 1 (Poisson 0.3: not in the paper)
    youngs_modulus: 4.88e7
    poisson_ratio: 0.3
    density: 1370
    restitution: 0.35
    friction: 0.44
    rolling_friction: 0.3        # CALIBRATED_MU_R (provisional 0.3)
  bed_walls:                   # the drop driver's box: the soil's own material
    youngs_modulus: 4.88e7
    poisson_ratio: 0.3
    density: 1370
    restitution: 0.35
    friction: 0.44
    rolling_friction: 0.3        # CALIBRATED_MU_R (provisional 0.3)

boxes:
  - name: bin
    lower: [-0.6, -0.6, 0.0]
    upper: [0.6, 0.6, 2.0]
    material: bed_walls
    open_top: true

particles:
  - random:
      lower: [-0.6, -0.6, 0.0]
      upper: [0.6, 0.6, 1.3]
      count: 1500
      radius: {min: 0.0405, max: 0.0495}
      material: regolith
      seed: 1

gravity: [0.0, 0.0, -9.81]

time:
  end: 6.0
  step_fraction_of_rayleigh: 0.2

output:
  frame_interval: 1.0
  history_interval: 0.01
