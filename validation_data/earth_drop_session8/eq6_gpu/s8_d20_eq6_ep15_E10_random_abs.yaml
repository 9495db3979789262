backend: cuda-double (NVIDIA H200, CUDA Graphs)
precision: double
bond_modulus_Pa: 4.88e+08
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
clumps: 110683
clump_union_porosity: 0.4176
clump_union_bulk_density: 797.8
particles: 221366
radius_mm: 45.0
radius_spread: 0.10
sphere_density: 1370
bed_side_m: 8.730
bed_depth_m: 1.940
margin_m: 1.940
porosity: 0.4176
bulk_density: 797.8
coordination: 3.915
stage1_stroke_m: 0.200
structures: 0
structure_mass_damping_per_s: 0
structure_stiffness_damping_s: 0
structure_exchange: none
threads: 1
bonds: 0
absorbing: true
fidelity: rigid_with_buffers
time_step_s: 1.85704e-05
step_fraction: 0.0500
absorbing_wave_speeds_from: contacts
absorbing_bulk_density: 757.1
absorbing_p_wave_speed_m_s: [86.651, 73.593, 73.593, 73.573, 73.573]
absorbing_s_wave_speed_m_s: [82.822, 71.095, 71.095, 71.079, 71.079]
first_contact_s: 0.00344
peak_leg_force_kN: 88.700
peak_leg_force_time_s: 0.01512
peak_leg_fz_kN: [88.305, 79.223, 81.845, 84.380]
peak_total_force_kN: 302.238
strut_contacts: true
peak_strut_force_kN: [0.000, 0.000, 0.000, 0.000]
peak_total_strut_force_kN: 0.000
max_strut_contact_count: 0
peak_buffer_force_kN: [50.000, 50.000, 50.000, 97.111]
max_pad_penetration_mm: [117.01, 127.81, 104.65, 74.48]
mean_max_pad_penetration_mm: 105.99
final_mean_pad_penetration_mm: 62.05
max_com_descent_mm: 273.81
time_of_max_com_descent_s: 0.08386
final_com_descent_mm: 225.64
landing_time_s: 0.08043
final_cabin_vz: 0.5716
max_buffer_stroke_mm: [155.14, 156.35, 182.75, 201.04]
lander_kinetic_start_J: 57512.9
lander_mechanical_start_J: 103756.2
lander_mechanical_end_J: 39478.4
buffer_crush_work_J: 34562.0
soil_dissipated_J: 29379.1
soil_mechanical_gain_J: -4439.4
soil_damping_J: 2279.0
soil_friction_J: 19942.8
bond_breakage_J: 0.0
bond_break_contact_J: 0.0
boundary_absorbed_J: 2191.5
broken_bonds: 0
max_particle_overlap_ratio_sampled: 0.145
ledger_E0_J: 57512.9
ledger_E1_J: 0.0
ledger_E2_J: -6764.9
ledger_E3_J: 34562.0
ledger_E4_J: 29715.8
ledger_E4_measured_J: 29715.7
structure_strain_J: 0.00
structure_kinetic_J: 0.00
structure_damping_J: 0.00
structure_frame_work_J: 0.00
peak_structure_strain_J: 0.00
time_of_peak_structure_strain_s: 0.00000
final_ledger_closure: 1.871e-06
max_ledger_closure: 2.011e-06
final_closure: -1.068e-07
max_closure: 1.148e-07
steps: 8078
wall_s: 21.3
bed_wall_s: 0.9
stopped: no (ran to the end)
