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
time_step_s: 6.11541e-06
step_fraction: 0.0500
absorbing_planes: all
absorbing_plane_names: [floor, wall_x_min, wall_x_max, wall_y_min, wall_y_max]
absorbing_wave_speeds_from: contacts
absorbing_bulk_density: 754.7
absorbing_p_wave_speed_m_s: [177.696, 152.980, 152.980, 153.254, 153.254]
absorbing_s_wave_speed_m_s: [169.957, 147.733, 147.733, 147.982, 147.982]
first_contact_s: 0.00568
peak_leg_force_kN: 249.016
peak_leg_force_time_s: 0.04996
peak_leg_fz_kN: [248.240, 101.320, 110.513, 119.372]
peak_total_force_kN: 472.852
strut_contacts: true
peak_strut_force_kN: [0.000, 0.000, 0.000, 0.000]
peak_total_strut_force_kN: 0.000
max_strut_contact_count: 0
peak_buffer_force_kN: [494.762, 50.000, 50.000, 50.000]
leg_cabin_force: hinge reaction + secondary struts on the cabin body (multibody)
peak_leg_cabin_force_kN: [488.904, 98.660, 127.378, 111.641]
peak_leg_cabin_fz_kN: [430.906, 88.608, 107.559, 92.525]
peak_leg_cabin_force_max_kN: 488.904
peak_leg_cabin_force_time_s: 0.04510
max_pad_penetration_mm: [80.83, 69.04, 59.30, 87.95]
mean_max_pad_penetration_mm: 74.28
final_mean_pad_penetration_mm: 51.17
max_com_descent_mm: 209.95
time_of_max_com_descent_s: 0.06810
final_com_descent_mm: 180.47
landing_time_s: 0.06240
final_cabin_vz: 0.0223
max_buffer_stroke_mm: [201.42, 120.94, 122.60, 193.02]
lander_kinetic_start_J: 57512.9
lander_mechanical_start_J: 103972.3
lander_mechanical_end_J: 40528.3
buffer_crush_work_J: 31677.8
soil_dissipated_J: 31520.0
soil_mechanical_gain_J: -2140.0
soil_damping_J: 2220.7
soil_friction_J: 20220.3
bond_breakage_J: 0.0
bond_break_contact_J: 0.0
boundary_absorbed_J: 1671.6
broken_bonds: 0
max_particle_overlap_ratio_sampled: 0.067
ledger_E0_J: 57512.9
ledger_E1_J: 0.0
ledger_E2_J: -5931.2
ledger_E3_J: 31677.8
ledger_E4_J: 31766.3
ledger_E4_measured_J: 31766.2
structure_strain_J: 0.00
structure_kinetic_J: 0.00
structure_damping_J: 0.00
structure_frame_work_J: 0.00
peak_structure_strain_J: 0.00
time_of_peak_structure_strain_s: 0.00000
final_ledger_closure: 1.526e-06
max_ledger_closure: 2.537e-06
final_closure: -8.730e-08
max_closure: 1.452e-07
steps: 24529
wall_s: 85.9
bed_wall_s: 48.3
box_face_outward_displacement_mean_mm: [1.948, -0.055, 0.214, 0.064, 0.014]
box_face_outward_displacement_max_mm: [6.650, 0.763, 3.446, 2.265, 1.068]
box_face_outward_displacement_sampled_peak_mean_mm: [1.998, 0.082, 0.286, 0.136, 0.077]
box_face_outward_displacement_sampled_peak_max_mm: [7.459, 0.850, 3.444, 2.264, 1.068]
stopped: no (ran to the end)
