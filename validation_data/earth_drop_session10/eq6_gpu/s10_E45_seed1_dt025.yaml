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
clumps: 110688
clump_union_porosity: 0.4198
clump_union_bulk_density: 794.8
grains: 110688
grain_porosity: 0.4198
grain_bulk_density: 794.8
grain_coordination: 6.529
grain_core_coordination: 6.683
grain_rattler_fraction: 0.0014
particles: 221376
radius_mm: 45.0
radius_spread: 0.10
sphere_density: 1370
bed_side_m: 8.730
bed_depth_m: 1.940
margin_m: 1.940
porosity: 0.4198
bulk_density: 794.8
coordination: 3.729
stage1_stroke_m: 0.200
structures: 0
structure_mass_damping_per_s: 0
structure_stiffness_damping_s: 0
structure_exchange: none
threads: 1
bonds: 0
absorbing: true
fidelity: rigid_with_buffers
time_step_s: 3.05770e-06
step_fraction: 0.0250
absorbing_planes: all
absorbing_plane_names: [floor, wall_x_min, wall_x_max, wall_y_min, wall_y_max]
absorbing_wave_speeds_from: contacts
absorbing_bulk_density: 754.7
absorbing_p_wave_speed_m_s: [177.696, 152.980, 152.980, 153.254, 153.254]
absorbing_s_wave_speed_m_s: [169.957, 147.733, 147.733, 147.982, 147.982]
first_contact_s: 0.00568
peak_leg_force_kN: 250.930
peak_leg_force_time_s: 0.04914
peak_leg_fz_kN: [249.126, 100.854, 111.061, 118.628]
peak_total_force_kN: 466.854
strut_contacts: true
peak_strut_force_kN: [0.000, 0.000, 0.000, 0.000]
peak_total_strut_force_kN: 0.000
max_strut_contact_count: 0
peak_buffer_force_kN: [490.521, 50.000, 50.000, 50.000]
leg_cabin_force: hinge reaction + secondary struts on the cabin body (multibody)
peak_leg_cabin_force_kN: [484.743, 99.207, 127.784, 111.555]
peak_leg_cabin_fz_kN: [427.075, 88.579, 107.329, 92.551]
peak_leg_cabin_force_max_kN: 484.743
peak_leg_cabin_force_time_s: 0.04514
max_pad_penetration_mm: [81.00, 68.98, 60.03, 88.37]
mean_max_pad_penetration_mm: 74.59
final_mean_pad_penetration_mm: 50.81
max_com_descent_mm: 210.20
time_of_max_com_descent_s: 0.06805
final_com_descent_mm: 180.61
landing_time_s: 0.06236
final_cabin_vz: 0.0234
max_buffer_stroke_mm: [201.42, 121.13, 121.95, 192.46]
lander_kinetic_start_J: 57512.9
lander_mechanical_start_J: 103972.3
lander_mechanical_end_J: 40542.1
buffer_crush_work_J: 31626.6
soil_dissipated_J: 31552.1
soil_mechanical_gain_J: -2134.9
soil_damping_J: 2217.0
soil_friction_J: 20254.0
bond_breakage_J: 0.0
bond_break_contact_J: 0.0
boundary_absorbed_J: 1661.6
broken_bonds: 0
max_particle_overlap_ratio_sampled: 0.067
ledger_E0_J: 57512.9
ledger_E1_J: 0.0
ledger_E2_J: -5917.5
ledger_E3_J: 31626.6
ledger_E4_J: 31803.6
ledger_E4_measured_J: 31803.6
structure_strain_J: 0.00
structure_kinetic_J: 0.00
structure_damping_J: 0.00
structure_frame_work_J: 0.00
peak_structure_strain_J: 0.00
time_of_peak_structure_strain_s: 0.00000
final_ledger_closure: 4.765e-07
max_ledger_closure: 7.643e-07
final_closure: -2.726e-08
max_closure: 4.373e-08
steps: 49057
wall_s: 62.1
bed_wall_s: 0.7
box_face_outward_displacement_mean_mm: [1.947, -0.049, 0.216, 0.060, 0.017]
box_face_outward_displacement_max_mm: [6.620, 0.770, 3.446, 2.264, 1.076]
box_face_outward_displacement_sampled_peak_mean_mm: [1.998, 0.086, 0.288, 0.132, 0.079]
box_face_outward_displacement_sampled_peak_max_mm: [7.413, 0.858, 3.445, 2.263, 1.075]
stopped: no (ran to the end)
