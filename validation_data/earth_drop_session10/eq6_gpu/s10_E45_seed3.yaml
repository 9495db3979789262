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
absorbing_bulk_density: 759.0
absorbing_p_wave_speed_m_s: [177.796, 153.001, 153.001, 152.739, 152.739]
absorbing_s_wave_speed_m_s: [170.015, 147.754, 147.754, 147.508, 147.508]
first_contact_s: 0.00298
peak_leg_force_kN: 137.111
peak_leg_force_time_s: 0.00614
peak_leg_fz_kN: [131.290, 131.488, 125.549, 130.207]
peak_total_force_kN: 375.134
strut_contacts: true
peak_strut_force_kN: [0.000, 0.000, 0.000, 0.000]
peak_total_strut_force_kN: 0.000
max_strut_contact_count: 0
peak_buffer_force_kN: [50.000, 50.000, 50.000, 234.895]
leg_cabin_force: hinge reaction + secondary struts on the cabin body (multibody)
peak_leg_cabin_force_kN: [93.771, 121.273, 83.483, 241.916]
peak_leg_cabin_fz_kN: [84.054, 102.195, 78.254, 231.159]
peak_leg_cabin_force_max_kN: 241.916
peak_leg_cabin_force_time_s: 0.05780
max_pad_penetration_mm: [74.89, 82.88, 82.46, 75.92]
mean_max_pad_penetration_mm: 79.04
final_mean_pad_penetration_mm: 63.89
max_com_descent_mm: 229.88
time_of_max_com_descent_s: 0.07135
final_com_descent_mm: 203.51
landing_time_s: 0.06836
final_cabin_vz: 0.0051
max_buffer_stroke_mm: [145.81, 152.04, 163.11, 201.18]
lander_kinetic_start_J: 57512.9
lander_mechanical_start_J: 103292.3
lander_mechanical_end_J: 39316.0
buffer_crush_work_J: 32898.1
soil_dissipated_J: 30811.8
soil_mechanical_gain_J: -1999.0
soil_damping_J: 1501.6
soil_friction_J: 20851.8
bond_breakage_J: 0.0
bond_break_contact_J: 0.0
boundary_absorbed_J: 1277.6
broken_bonds: 0
max_particle_overlap_ratio_sampled: 0.053
ledger_E0_J: 57512.9
ledger_E1_J: 0.0
ledger_E2_J: -6463.5
ledger_E3_J: 32898.1
ledger_E4_J: 31078.2
ledger_E4_measured_J: 31078.2
structure_strain_J: 0.00
structure_kinetic_J: 0.00
structure_damping_J: 0.00
structure_frame_work_J: 0.00
peak_structure_strain_J: 0.00
time_of_peak_structure_strain_s: 0.00000
final_ledger_closure: -3.711e-09
max_ledger_closure: 8.492e-07
final_closure: 2.121e-10
max_closure: 4.853e-08
steps: 24529
wall_s: 86.0
bed_wall_s: 48.0
box_face_outward_displacement_mean_mm: [1.855, 0.110, 0.114, -0.018, 0.001]
box_face_outward_displacement_max_mm: [5.590, 1.076, 2.855, 0.940, 1.050]
box_face_outward_displacement_sampled_peak_mean_mm: [1.939, 0.168, 0.195, 0.055, 0.089]
box_face_outward_displacement_sampled_peak_max_mm: [5.863, 1.204, 2.853, 0.954, 1.098]
stopped: no (ran to the end)
