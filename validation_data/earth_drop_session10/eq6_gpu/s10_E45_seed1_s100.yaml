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
absorbing_bulk_density: 754.7
absorbing_p_wave_speed_m_s: [177.696, 152.980, 152.980, 153.254, 153.254]
absorbing_s_wave_speed_m_s: [169.957, 147.733, 147.733, 147.982, 147.982]
first_contact_s: 0.00568
peak_leg_force_kN: 176.250
peak_leg_force_time_s: 0.03228
peak_leg_fz_kN: [173.028, 158.063, 116.875, 141.317]
peak_total_force_kN: 510.883
strut_contacts: true
peak_strut_force_kN: [0.000, 0.000, 0.000, 0.000]
peak_total_strut_force_kN: 0.000
max_strut_contact_count: 0
peak_buffer_force_kN: [90.000, 90.000, 88.835, 90.000]
leg_cabin_force: hinge reaction + secondary struts on the cabin body (multibody)
peak_leg_cabin_force_kN: [135.820, 164.388, 122.894, 146.975]
peak_leg_cabin_fz_kN: [129.050, 150.753, 118.795, 133.662]
peak_leg_cabin_force_max_kN: 164.388
peak_leg_cabin_force_time_s: 0.04256
max_pad_penetration_mm: [71.75, 72.00, 74.96, 85.92]
mean_max_pad_penetration_mm: 76.16
final_mean_pad_penetration_mm: 42.84
max_com_descent_mm: 189.23
time_of_max_com_descent_s: 0.05815
final_com_descent_mm: 140.73
landing_time_s: 0.05244
final_cabin_vz: 0.1353
max_buffer_stroke_mm: [183.67, 117.48, 101.78, 138.98]
lander_kinetic_start_J: 57512.9
lander_mechanical_start_J: 103972.3
lander_mechanical_end_J: 41380.4
buffer_crush_work_J: 32125.4
soil_dissipated_J: 30245.5
soil_mechanical_gain_J: -2198.8
soil_damping_J: 1943.1
soil_friction_J: 18803.9
bond_breakage_J: 0.0
bond_break_contact_J: 0.0
boundary_absorbed_J: 1802.4
broken_bonds: 0
max_particle_overlap_ratio_sampled: 0.050
ledger_E0_J: 57512.9
ledger_E1_J: 0.0
ledger_E2_J: -5079.1
ledger_E3_J: 32125.4
ledger_E4_J: 30466.5
ledger_E4_measured_J: 30466.4
structure_strain_J: 0.00
structure_kinetic_J: 0.00
structure_damping_J: 0.00
structure_frame_work_J: 0.00
peak_structure_strain_J: 0.00
time_of_peak_structure_strain_s: 0.00000
final_ledger_closure: 1.508e-06
max_ledger_closure: 1.814e-06
final_closure: -8.626e-08
max_closure: 1.038e-07
steps: 24529
wall_s: 38.9
bed_wall_s: 0.7
box_face_outward_displacement_mean_mm: [1.988, -0.014, 0.111, 0.083, -0.040]
box_face_outward_displacement_max_mm: [6.269, 0.856, 3.548, 2.202, 0.959]
box_face_outward_displacement_sampled_peak_mean_mm: [2.055, 0.094, 0.204, 0.150, 0.065]
box_face_outward_displacement_sampled_peak_max_mm: [6.433, 0.898, 3.546, 2.202, 0.958]
stopped: no (ran to the end)
