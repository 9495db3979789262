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
clumps: 110813
clump_union_porosity: 0.4196
clump_union_bulk_density: 795.1
grains: 110813
grain_porosity: 0.4196
grain_bulk_density: 795.1
grain_coordination: 6.520
grain_core_coordination: 6.673
grain_rattler_fraction: 0.0016
particles: 221626
radius_mm: 45.0
radius_spread: 0.10
sphere_density: 1370
bed_side_m: 8.730
bed_depth_m: 1.940
margin_m: 1.940
porosity: 0.4196
bulk_density: 795.1
coordination: 3.725
stage1_stroke_m: 0.200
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
absorbing_bulk_density: 753.4
absorbing_p_wave_speed_m_s: [177.496, 152.787, 152.787, 153.241, 153.241]
absorbing_s_wave_speed_m_s: [169.762, 147.561, 147.561, 147.973, 147.973]
first_contact_s: 0.00409
peak_leg_force_kN: 105.774
peak_leg_force_time_s: 0.03589
peak_leg_fz_kN: [90.320, 102.777, 94.334, 95.108]
peak_total_force_kN: 326.695
strut_contacts: true
peak_strut_force_kN: [0.000, 0.000, 0.000, 0.000]
peak_total_strut_force_kN: 0.000
max_strut_contact_count: 0
peak_buffer_force_kN: [50.000, 104.684, 50.000, 50.000]
leg_cabin_force: hinge reaction + secondary struts on the cabin body (multibody)
peak_leg_cabin_force_kN: [98.559, 110.768, 103.182, 84.642]
peak_leg_cabin_fz_kN: [88.683, 108.507, 90.215, 78.891]
peak_leg_cabin_force_max_kN: 110.768
peak_leg_cabin_force_time_s: 0.07708
max_pad_penetration_mm: [89.04, 88.80, 82.61, 90.11]
mean_max_pad_penetration_mm: 87.64
final_mean_pad_penetration_mm: 74.25
max_com_descent_mm: 245.68
time_of_max_com_descent_s: 0.08041
final_com_descent_mm: 226.00
landing_time_s: 0.07631
final_cabin_vz: -0.0060
max_buffer_stroke_mm: [171.00, 201.05, 165.91, 165.27]
lander_kinetic_start_J: 57512.9
lander_mechanical_start_J: 103964.4
lander_mechanical_end_J: 39129.3
buffer_crush_work_J: 34959.5
soil_dissipated_J: 29735.5
soil_mechanical_gain_J: -2202.0
soil_damping_J: 1384.7
soil_friction_J: 20571.5
bond_breakage_J: 0.0
bond_break_contact_J: 0.0
boundary_absorbed_J: 1109.6
broken_bonds: 0
max_particle_overlap_ratio_sampled: 0.045
ledger_E0_J: 57512.9
ledger_E1_J: 0.0
ledger_E2_J: -7322.2
ledger_E3_J: 34959.5
ledger_E4_J: 29875.5
ledger_E4_measured_J: 29875.5
structure_strain_J: 0.00
structure_kinetic_J: 0.00
structure_damping_J: 0.00
structure_frame_work_J: 0.00
peak_structure_strain_J: 0.00
time_of_peak_structure_strain_s: 0.00000
final_ledger_closure: 1.079e-06
max_ledger_closure: 1.083e-06
final_closure: -6.168e-08
max_closure: 6.192e-08
steps: 24529
wall_s: 87.7
bed_wall_s: 47.7
box_face_outward_displacement_mean_mm: [1.919, -0.002, 0.048, 0.015, 0.054]
box_face_outward_displacement_max_mm: [5.139, 2.024, 3.847, 1.278, 1.174]
box_face_outward_displacement_sampled_peak_mean_mm: [1.974, 0.079, 0.104, 0.084, 0.124]
box_face_outward_displacement_sampled_peak_max_mm: [5.340, 2.023, 3.845, 1.285, 1.173]
stopped: no (ran to the end)
