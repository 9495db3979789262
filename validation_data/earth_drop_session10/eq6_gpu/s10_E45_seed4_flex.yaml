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
structures: 13
structure_mass_damping_per_s: 0
structure_stiffness_damping_s: 0
structure_exchange: implicit
threads: 16
bonds: 0
absorbing: true
fidelity: flexible
time_step_s: 6.11542e-06
step_fraction: 0.0500
absorbing_planes: all
absorbing_plane_names: [floor, wall_x_min, wall_x_max, wall_y_min, wall_y_max]
absorbing_wave_speeds_from: contacts
absorbing_bulk_density: 753.4
absorbing_p_wave_speed_m_s: [177.496, 152.787, 152.787, 153.241, 153.241]
absorbing_s_wave_speed_m_s: [169.762, 147.561, 147.561, 147.973, 147.973]
first_contact_s: 0.00409
peak_leg_force_kN: 125.363
peak_leg_force_time_s: 0.05179
peak_leg_fz_kN: [104.219, 107.136, 118.447, 91.942]
peak_total_force_kN: 336.435
strut_contacts: true
peak_strut_force_kN: [0.000, 0.000, 0.000, 0.000]
peak_total_strut_force_kN: 0.000
max_strut_contact_count: 0
peak_buffer_force_kN: [50.000, 50.000, 50.000, 50.000]
leg_cabin_force: hinge reaction + secondary struts on the cabin body (multibody; the FEM structures ride on the bodies and do not carry it)
peak_leg_cabin_force_kN: [97.795, 94.509, 100.937, 84.458]
peak_leg_cabin_fz_kN: [88.162, 84.924, 89.063, 79.095]
peak_leg_cabin_force_max_kN: 100.937
peak_leg_cabin_force_time_s: 0.03420
max_pad_penetration_mm: [90.85, 85.55, 81.16, 92.37]
mean_max_pad_penetration_mm: 87.48
final_mean_pad_penetration_mm: 70.91
max_com_descent_mm: 247.68
time_of_max_com_descent_s: 0.08036
final_com_descent_mm: 225.13
landing_time_s: 0.07625
final_cabin_vz: 0.0481
max_buffer_stroke_mm: [171.45, 199.63, 169.17, 169.03]
lander_kinetic_start_J: 57512.9
lander_mechanical_start_J: 103964.4
lander_mechanical_end_J: 39189.5
buffer_crush_work_J: 35263.9
soil_dissipated_J: 31097.2
soil_mechanical_gain_J: -2210.5
soil_damping_J: 2753.7
soil_friction_J: 20557.8
bond_breakage_J: 0.0
bond_break_contact_J: 0.0
boundary_absorbed_J: 1108.3
broken_bonds: 0
max_particle_overlap_ratio_sampled: 0.045
ledger_E0_J: 57512.9
ledger_E1_J: 1059.5
ledger_E2_J: -7114.1
ledger_E3_J: 35263.9
ledger_E4_J: 29521.9
ledger_E4_measured_J: 31240.9
structure_strain_J: 1059.54
structure_kinetic_J: 147.97
structure_damping_J: 0.00
structure_frame_work_J: 1218.34
peak_structure_strain_J: 1496.77
time_of_peak_structure_strain_s: 0.07324
final_ledger_closure: -2.989e-02
max_ledger_closure: 2.989e-02
final_closure: 1.709e-03
max_closure: 1.709e-03
steps: 24529
wall_s: 102.7
bed_wall_s: 0.8
box_face_outward_displacement_mean_mm: [1.929, -0.001, 0.051, 0.025, 0.044]
box_face_outward_displacement_max_mm: [5.158, 2.021, 3.847, 1.353, 1.156]
box_face_outward_displacement_sampled_peak_mean_mm: [1.983, 0.080, 0.106, 0.099, 0.126]
box_face_outward_displacement_sampled_peak_max_mm: [5.377, 2.021, 3.846, 1.360, 1.156]
stopped: no (ran to the end)
