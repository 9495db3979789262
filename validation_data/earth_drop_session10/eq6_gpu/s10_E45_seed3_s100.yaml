backend: cuda-double (NVIDIA H100 80GB HBM3, CUDA Graphs)
precision: double
bond_modulus_Pa: 4.5e+09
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
clumps: 110260
clump_union_porosity: 0.4192
clump_union_bulk_density: 795.6
grains: 110260
grain_porosity: 0.4192
grain_bulk_density: 795.6
grain_coordination: 6.516
grain_core_coordination: 6.674
grain_rattler_fraction: 0.0017
particles: 220520
radius_mm: 45.0
radius_spread: 0.10
sphere_density: 1370
bed_side_m: 8.730
bed_depth_m: 1.940
margin_m: 1.940
porosity: 0.4192
bulk_density: 795.6
coordination: 3.720
stage1_stroke_m: 0.100
structures: 0
structure_mass_damping_per_s: 0
structure_stiffness_damping_s: 0
structure_exchange: none
threads: 1
bonds: 0
absorbing: true
fidelity: rigid_with_buffers
time_step_s: 6.11542e-06
step_fraction: 0.0500
absorbing_planes: all
absorbing_plane_names: [floor, wall_x_min, wall_x_max, wall_y_min, wall_y_max]
absorbing_wave_speeds_from: contacts
absorbing_bulk_density: 759.0
absorbing_p_wave_speed_m_s: [177.796, 153.001, 153.001, 152.739, 152.739]
absorbing_s_wave_speed_m_s: [170.015, 147.754, 147.754, 147.508, 147.508]
first_contact_s: 0.00298
peak_leg_force_kN: 174.550
peak_leg_force_time_s: 0.03455
peak_leg_fz_kN: [131.290, 160.314, 130.461, 148.522]
peak_total_force_kN: 540.325
strut_contacts: true
peak_strut_force_kN: [0.000, 0.000, 0.000, 0.000]
peak_total_strut_force_kN: 0.000
max_strut_contact_count: 0
peak_buffer_force_kN: [90.000, 90.000, 90.000, 90.000]
leg_cabin_force: hinge reaction + secondary struts on the cabin body (multibody)
peak_leg_cabin_force_kN: [119.293, 170.385, 131.831, 151.579]
peak_leg_cabin_fz_kN: [117.814, 154.667, 126.138, 141.672]
peak_leg_cabin_force_max_kN: 170.385
peak_leg_cabin_force_time_s: 0.03337
max_pad_penetration_mm: [79.42, 83.65, 80.80, 75.92]
mean_max_pad_penetration_mm: 79.95
final_mean_pad_penetration_mm: 58.22
max_com_descent_mm: 201.49
time_of_max_com_descent_s: 0.05752
final_com_descent_mm: 168.95
landing_time_s: 0.05451
final_cabin_vz: -0.0562
max_buffer_stroke_mm: [111.20, 120.92, 125.31, 155.14]
lander_kinetic_start_J: 57512.9
lander_mechanical_start_J: 103292.3
lander_mechanical_end_J: 40396.8
buffer_crush_work_J: 29483.3
soil_dissipated_J: 33128.8
soil_mechanical_gain_J: -1979.1
soil_damping_J: 1638.8
soil_friction_J: 21906.5
bond_breakage_J: 0.0
bond_break_contact_J: 0.0
boundary_absorbed_J: 1655.1
broken_bonds: 0
max_particle_overlap_ratio_sampled: 0.060
ledger_E0_J: 57512.9
ledger_E1_J: 0.0
ledger_E2_J: -5382.6
ledger_E3_J: 29483.3
ledger_E4_J: 33412.1
ledger_E4_measured_J: 33412.1
structure_strain_J: 0.00
structure_kinetic_J: 0.00
structure_damping_J: 0.00
structure_frame_work_J: 0.00
peak_structure_strain_J: 0.00
time_of_peak_structure_strain_s: 0.00000
final_ledger_closure: -6.948e-09
max_ledger_closure: 8.492e-07
final_closure: 3.971e-10
max_closure: 4.853e-08
steps: 24529
wall_s: 91.5
bed_wall_s: 49.5
box_face_outward_displacement_mean_mm: [1.836, 0.142, 0.156, 0.017, 0.090]
box_face_outward_displacement_max_mm: [5.638, 1.068, 2.906, 0.962, 1.126]
box_face_outward_displacement_sampled_peak_mean_mm: [1.925, 0.223, 0.278, 0.134, 0.195]
box_face_outward_displacement_sampled_peak_max_mm: [5.785, 1.266, 2.905, 0.964, 1.228]
stopped: no (ran to the end)
