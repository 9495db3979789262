backend: cpu-reference
precision: double
bond_modulus_Pa: 4.88e+08
bond_poisson_ratio: 0.3000
bond_radius_multiplier: 1.000
bond_contact_in_parallel: false
soil: unbonded
rolling_friction: 1.5
rolling_model: elastic_plastic
deposition_rolling_friction: 0
pad_rolling_friction: 0
levelled: true
grain: dimer
placement: random
member_spacing: 2
clumps: 20427
clump_union_porosity: 0.4237
clump_union_bulk_density: 789.5
grains: 20427
grain_porosity: 0.4237
grain_bulk_density: 789.5
grain_coordination: 6.523
grain_core_coordination: 6.984
grain_rattler_fraction: 0.0037
particles: 40854
radius_mm: 45.0
radius_spread: 0.10
sphere_density: 1370
bed_side_m: 5.850
bed_depth_m: 0.800
margin_m: 0.500
porosity: 0.4237
bulk_density: 789.5
coordination: 3.710
stage1_stroke_m: 0.200
structures: 0
structure_mass_damping_per_s: 0
structure_stiffness_damping_s: 0
structure_exchange: none
threads: 2
bonds: 0
absorbing: true
fidelity: rigid_with_buffers
time_step_s: 1.85704e-05
step_fraction: 0.0500
absorbing_planes: sides
absorbing_plane_names: [wall_x_min, wall_x_max, wall_y_min, wall_y_max]
absorbing_wave_speeds_from: contacts
absorbing_bulk_density: 704.9
absorbing_p_wave_speed_m_s: [64.343, 64.343, 64.140, 64.140]
absorbing_s_wave_speed_m_s: [62.099, 62.099, 61.897, 61.897]
first_contact_s: 0.00230
peak_leg_force_kN: 101.750
peak_leg_force_time_s: 0.04732
peak_leg_fz_kN: [83.774, 93.406, 85.835, 82.732]
peak_total_force_kN: 330.694
strut_contacts: true
peak_strut_force_kN: [0.000, 0.000, 0.000, 0.000]
peak_total_strut_force_kN: 0.000
max_strut_contact_count: 0
peak_buffer_force_kN: [50.000, 50.000, 50.000, 50.000]
max_pad_penetration_mm: [122.30, 93.62, 109.69, 84.80]
mean_max_pad_penetration_mm: 102.60
final_mean_pad_penetration_mm: 52.87
max_com_descent_mm: 262.98
time_of_max_com_descent_s: 0.07772
final_com_descent_mm: 206.76
landing_time_s: 0.07540
final_cabin_vz: 0.5975
max_buffer_stroke_mm: [161.41, 161.15, 186.46, 150.05]
lander_kinetic_start_J: 57512.9
lander_mechanical_start_J: 104014.2
lander_mechanical_end_J: 40588.1
buffer_crush_work_J: 32754.1
soil_dissipated_J: 30336.1
soil_mechanical_gain_J: 296.4
soil_damping_J: 1929.3
soil_friction_J: 21130.1
bond_breakage_J: 0.0
bond_break_contact_J: 0.0
boundary_absorbed_J: 145.5
broken_bonds: 0
max_particle_overlap_ratio_sampled: 0.189
ledger_E0_J: 57512.9
ledger_E1_J: 0.0
ledger_E2_J: -5913.3
ledger_E3_J: 32754.1
ledger_E4_J: 30672.0
ledger_E4_measured_J: 30672.0
structure_strain_J: 0.00
structure_kinetic_J: 0.00
structure_damping_J: 0.00
structure_frame_work_J: 0.00
peak_structure_strain_J: 0.00
time_of_peak_structure_strain_s: 0.00000
final_ledger_closure: 6.429e-07
max_ledger_closure: 8.889e-07
final_closure: -1.762e-06
max_closure: 2.436e-06
steps: 8078
wall_s: 583.0
bed_wall_s: 0.1
box_face_outward_displacement_mean_mm: [0.005, 0.803, 1.195, 0.413, 0.887]
box_face_outward_displacement_max_mm: [2.487, 7.509, 14.478, 2.755, 5.628]
stopped: no (ran to the end)
