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
absorbing_bulk_density: 753.4
absorbing_p_wave_speed_m_s: [177.496, 152.787, 152.787, 153.241, 153.241]
absorbing_s_wave_speed_m_s: [169.762, 147.561, 147.561, 147.973, 147.973]
first_contact_s: 0.00409
peak_leg_force_kN: 152.123
peak_leg_force_time_s: 0.04038
peak_leg_fz_kN: [143.450, 132.073, 144.080, 128.816]
peak_total_force_kN: 538.680
strut_contacts: true
peak_strut_force_kN: [0.000, 0.000, 0.000, 0.000]
peak_total_strut_force_kN: 0.000
max_strut_contact_count: 0
peak_buffer_force_kN: [90.000, 90.000, 90.000, 90.000]
leg_cabin_force: hinge reaction + secondary struts on the cabin body (multibody)
peak_leg_cabin_force_kN: [146.709, 122.984, 147.696, 127.916]
peak_leg_cabin_fz_kN: [139.114, 120.033, 137.935, 124.826]
peak_leg_cabin_force_max_kN: 147.696
peak_leg_cabin_force_time_s: 0.04015
max_pad_penetration_mm: [78.54, 74.62, 79.63, 95.19]
mean_max_pad_penetration_mm: 81.99
final_mean_pad_penetration_mm: 48.43
max_com_descent_mm: 207.72
time_of_max_com_descent_s: 0.05947
final_com_descent_mm: 160.63
landing_time_s: 0.05536
final_cabin_vz: 0.1270
max_buffer_stroke_mm: [128.34, 147.79, 131.02, 132.84]
lander_kinetic_start_J: 57512.9
lander_mechanical_start_J: 103964.4
lander_mechanical_end_J: 41148.9
buffer_crush_work_J: 31951.9
soil_dissipated_J: 30687.9
soil_mechanical_gain_J: -2257.8
soil_damping_J: 1472.8
soil_friction_J: 20689.5
bond_breakage_J: 0.0
bond_break_contact_J: 0.0
boundary_absorbed_J: 1655.5
broken_bonds: 0
max_particle_overlap_ratio_sampled: 0.059
ledger_E0_J: 57512.9
ledger_E1_J: 0.0
ledger_E2_J: -5302.7
ledger_E3_J: 31951.9
ledger_E4_J: 30863.6
ledger_E4_measured_J: 30863.5
structure_strain_J: 0.00
structure_kinetic_J: 0.00
structure_damping_J: 0.00
structure_frame_work_J: 0.00
peak_structure_strain_J: 0.00
time_of_peak_structure_strain_s: 0.00000
final_ledger_closure: 1.120e-06
max_ledger_closure: 1.120e-06
final_closure: -6.407e-08
max_closure: 6.407e-08
steps: 24529
wall_s: 42.8
bed_wall_s: 0.8
box_face_outward_displacement_mean_mm: [1.984, 0.004, 0.078, 0.045, 0.120]
box_face_outward_displacement_max_mm: [5.809, 2.001, 3.836, 1.361, 1.335]
box_face_outward_displacement_sampled_peak_mean_mm: [2.040, 0.101, 0.169, 0.178, 0.223]
box_face_outward_displacement_sampled_peak_max_mm: [5.808, 2.000, 3.834, 1.395, 1.356]
stopped: no (ran to the end)
