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
absorbing_model: spring_dashpot
absorbing_source_distance_m: [2.0385, 4.3650, 4.3650, 4.3650, 4.3650]
absorbing_normal_stiffness_per_area_Pa_m: [1.42016e+07, 5.01105e+06, 5.01109e+06, 5.03909e+06, 5.03908e+06]
absorbing_plane_names: [floor, wall_x_min, wall_x_max, wall_y_min, wall_y_max]
absorbing_wave_speeds_from: contacts
absorbing_bulk_density: 753.4
absorbing_p_wave_speed_m_s: [177.496, 152.787, 152.787, 153.241, 153.241]
absorbing_s_wave_speed_m_s: [169.762, 147.561, 147.561, 147.973, 147.973]
first_contact_s: 0.00409
peak_leg_force_kN: 105.915
peak_leg_force_time_s: 0.03620
peak_leg_fz_kN: [92.988, 102.777, 93.931, 95.107]
peak_total_force_kN: 329.210
strut_contacts: true
peak_strut_force_kN: [0.000, 0.000, 0.000, 0.000]
peak_total_strut_force_kN: 0.000
max_strut_contact_count: 0
peak_buffer_force_kN: [50.000, 146.109, 50.000, 50.000]
leg_cabin_force: hinge reaction + secondary struts on the cabin body (multibody)
peak_leg_cabin_force_kN: [98.943, 148.634, 104.473, 84.648]
peak_leg_cabin_fz_kN: [88.984, 140.762, 91.030, 78.895]
peak_leg_cabin_force_max_kN: 148.634
peak_leg_cabin_force_time_s: 0.07264
max_pad_penetration_mm: [86.85, 87.76, 81.35, 87.44]
mean_max_pad_penetration_mm: 85.85
final_mean_pad_penetration_mm: 68.04
max_com_descent_mm: 244.13
time_of_max_com_descent_s: 0.07942
final_com_descent_mm: 222.94
landing_time_s: 0.07532
final_cabin_vz: 0.0070
max_buffer_stroke_mm: [173.29, 201.09, 163.56, 165.44]
lander_kinetic_start_J: 57512.9
lander_mechanical_start_J: 103964.4
lander_mechanical_end_J: 39211.5
buffer_crush_work_J: 34964.4
soil_dissipated_J: 29686.6
soil_mechanical_gain_J: 97.6
soil_damping_J: 1399.5
soil_friction_J: 21087.1
bond_breakage_J: 0.0
bond_break_contact_J: 0.0
boundary_absorbed_J: 323.4
broken_bonds: 0
max_particle_overlap_ratio_sampled: 0.046
ledger_E0_J: 57512.9
ledger_E1_J: 0.0
ledger_E2_J: -7240.1
ledger_E3_J: 34964.4
ledger_E4_J: 29788.6
ledger_E4_measured_J: 29788.5
structure_strain_J: 0.00
structure_kinetic_J: 0.00
structure_damping_J: 0.00
structure_frame_work_J: 0.00
peak_structure_strain_J: 0.00
time_of_peak_structure_strain_s: 0.00000
final_ledger_closure: 1.077e-06
max_ledger_closure: 1.136e-06
final_closure: -6.161e-08
max_closure: 6.495e-08
steps: 24529
wall_s: 42.2
bed_wall_s: 0.7
box_face_outward_displacement_mean_mm: [-0.002, 0.019, 0.022, 0.014, 0.023]
box_face_outward_displacement_max_mm: [0.184, 0.252, 0.511, 0.179, 0.168]
box_face_outward_displacement_sampled_peak_mean_mm: [0.350, 0.111, 0.089, 0.075, 0.091]
box_face_outward_displacement_sampled_peak_max_mm: [1.283, 0.393, 0.510, 0.281, 0.262]
boundary_elastic_sampled_peak_J: 146.1
boundary_elastic_sampled_peak_time_s: 0.0525
stopped: no (ran to the end)
