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
clumps: 110743
clump_union_porosity: 0.4199
clump_union_bulk_density: 794.8
grains: 110743
grain_porosity: 0.4199
grain_bulk_density: 794.8
grain_coordination: 6.531
grain_core_coordination: 6.682
grain_rattler_fraction: 0.0014
particles: 221486
radius_mm: 45.0
radius_spread: 0.10
sphere_density: 1370
bed_side_m: 8.730
bed_depth_m: 1.940
margin_m: 1.940
porosity: 0.4199
bulk_density: 794.8
coordination: 3.729
stage1_stroke_m: 0.100
structures: 0
structure_mass_damping_per_s: 0
structure_stiffness_damping_s: 0
structure_exchange: none
threads: 1
bonds: 0
absorbing: true
fidelity: rigid_with_buffers
time_step_s: 6.11541e-06
step_fraction: 0.0500
absorbing_planes: all
absorbing_plane_names: [floor, wall_x_min, wall_x_max, wall_y_min, wall_y_max]
absorbing_wave_speeds_from: contacts
absorbing_bulk_density: 754.2
absorbing_p_wave_speed_m_s: [177.650, 153.326, 153.326, 153.273, 153.273]
absorbing_s_wave_speed_m_s: [169.890, 148.046, 148.046, 147.985, 147.985]
first_contact_s: 0.00420
peak_leg_force_kN: 156.573
peak_leg_force_time_s: 0.03138
peak_leg_fz_kN: [125.251, 150.722, 122.127, 146.888]
peak_total_force_kN: 491.924
strut_contacts: true
peak_strut_force_kN: [0.000, 0.000, 0.000, 0.000]
peak_total_strut_force_kN: 0.000
max_strut_contact_count: 0
peak_buffer_force_kN: [90.000, 90.000, 90.000, 90.000]
leg_cabin_force: hinge reaction + secondary struts on the cabin body (multibody)
peak_leg_cabin_force_kN: [121.611, 150.615, 113.444, 149.033]
peak_leg_cabin_fz_kN: [117.843, 140.453, 112.091, 138.169]
peak_leg_cabin_force_max_kN: 150.615
peak_leg_cabin_force_time_s: 0.03203
max_pad_penetration_mm: [90.41, 90.75, 105.34, 108.75]
mean_max_pad_penetration_mm: 98.81
final_mean_pad_penetration_mm: 79.32
max_com_descent_mm: 206.15
time_of_max_com_descent_s: 0.06211
final_com_descent_mm: 165.43
landing_time_s: 0.05791
final_cabin_vz: 0.0892
max_buffer_stroke_mm: [126.46, 144.77, 137.89, 114.47]
lander_kinetic_start_J: 57512.9
lander_mechanical_start_J: 104010.6
lander_mechanical_end_J: 40969.1
buffer_crush_work_J: 30474.7
soil_dissipated_J: 32351.6
soil_mechanical_gain_J: -2148.9
soil_damping_J: 1828.9
soil_friction_J: 22886.5
bond_breakage_J: 0.0
bond_break_contact_J: 0.0
boundary_absorbed_J: 1544.3
broken_bonds: 0
max_particle_overlap_ratio_sampled: 0.072
ledger_E0_J: 57512.9
ledger_E1_J: 0.0
ledger_E2_J: -5528.7
ledger_E3_J: 30474.7
ledger_E4_J: 32566.8
ledger_E4_measured_J: 32566.7
structure_strain_J: 0.00
structure_kinetic_J: 0.00
structure_damping_J: 0.00
structure_frame_work_J: 0.00
peak_structure_strain_J: 0.00
time_of_peak_structure_strain_s: 0.00000
final_ledger_closure: 1.440e-06
max_ledger_closure: 1.440e-06
final_closure: -8.241e-08
max_closure: 8.241e-08
steps: 24529
wall_s: 40.0
bed_wall_s: 0.7
box_face_outward_displacement_mean_mm: [1.915, 0.144, 0.067, 0.029, 0.145]
box_face_outward_displacement_max_mm: [5.686, 1.312, 1.736, 3.368, 1.254]
box_face_outward_displacement_sampled_peak_mean_mm: [1.978, 0.247, 0.178, 0.168, 0.271]
box_face_outward_displacement_sampled_peak_max_mm: [6.281, 1.435, 1.735, 3.367, 1.352]
stopped: no (ran to the end)
