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
absorbing_bulk_density: 754.2
absorbing_p_wave_speed_m_s: [177.650, 153.326, 153.326, 153.273, 153.273]
absorbing_s_wave_speed_m_s: [169.890, 148.046, 148.046, 147.985, 147.985]
first_contact_s: 0.00420
peak_leg_force_kN: 127.996
peak_leg_force_time_s: 0.00972
peak_leg_fz_kN: [125.251, 113.857, 122.127, 115.853]
peak_total_force_kN: 363.640
strut_contacts: true
peak_strut_force_kN: [0.000, 0.000, 0.000, 0.000]
peak_total_strut_force_kN: 0.000
max_strut_contact_count: 0
peak_buffer_force_kN: [50.000, 219.753, 50.000, 50.000]
leg_cabin_force: hinge reaction + secondary struts on the cabin body (multibody)
peak_leg_cabin_force_kN: [118.404, 221.503, 87.849, 116.273]
peak_leg_cabin_fz_kN: [99.694, 207.295, 79.214, 98.860]
peak_leg_cabin_force_max_kN: 221.503
peak_leg_cabin_force_time_s: 0.06444
max_pad_penetration_mm: [82.86, 96.45, 98.99, 105.93]
mean_max_pad_penetration_mm: 96.06
final_mean_pad_penetration_mm: 87.33
max_com_descent_mm: 244.84
time_of_max_com_descent_s: 0.08108
final_com_descent_mm: 228.84
landing_time_s: 0.07687
final_cabin_vz: -0.0528
max_buffer_stroke_mm: [157.46, 201.16, 195.65, 147.55]
lander_kinetic_start_J: 57512.9
lander_mechanical_start_J: 104010.6
lander_mechanical_end_J: 39048.5
buffer_crush_work_J: 34883.3
soil_dissipated_J: 29891.3
soil_mechanical_gain_J: -2101.0
soil_damping_J: 1645.0
soil_friction_J: 21436.0
bond_breakage_J: 0.0
bond_break_contact_J: 0.0
boundary_absorbed_J: 1097.5
broken_bonds: 0
max_particle_overlap_ratio_sampled: 0.061
ledger_E0_J: 57512.9
ledger_E1_J: 0.0
ledger_E2_J: -7449.2
ledger_E3_J: 34883.3
ledger_E4_J: 30078.8
ledger_E4_measured_J: 30078.7
structure_strain_J: 0.00
structure_kinetic_J: 0.00
structure_damping_J: 0.00
structure_frame_work_J: 0.00
peak_structure_strain_J: 0.00
time_of_peak_structure_strain_s: 0.00000
final_ledger_closure: 1.278e-06
max_ledger_closure: 1.432e-06
final_closure: -7.312e-08
max_closure: 8.197e-08
steps: 24529
wall_s: 88.2
bed_wall_s: 49.6
box_face_outward_displacement_mean_mm: [1.869, 0.055, 0.044, -0.025, 0.095]
box_face_outward_displacement_max_mm: [5.295, 1.023, 1.731, 3.382, 1.210]
box_face_outward_displacement_sampled_peak_mean_mm: [1.929, 0.127, 0.095, 0.087, 0.151]
box_face_outward_displacement_sampled_peak_max_mm: [5.295, 1.135, 1.730, 3.381, 1.210]
stopped: no (ran to the end)
