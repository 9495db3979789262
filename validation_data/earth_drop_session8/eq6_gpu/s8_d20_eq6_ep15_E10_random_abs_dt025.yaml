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
time_step_s: 9.28521e-06
step_fraction: 0.0250
absorbing_wave_speeds_from: contacts
absorbing_bulk_density: 757.1
absorbing_p_wave_speed_m_s: [86.651, 73.593, 73.593, 73.573, 73.573]
absorbing_s_wave_speed_m_s: [82.822, 71.095, 71.095, 71.079, 71.079]
first_contact_s: 0.00344
peak_leg_force_kN: 88.867
peak_leg_force_time_s: 0.01511
peak_leg_fz_kN: [88.419, 78.806, 81.890, 84.148]
peak_total_force_kN: 301.590
strut_contacts: true
peak_strut_force_kN: [0.000, 0.000, 0.000, 0.000]
peak_total_strut_force_kN: 0.000
max_strut_contact_count: 0
peak_buffer_force_kN: [50.000, 50.000, 50.000, 79.356]
max_pad_penetration_mm: [116.92, 128.11, 104.67, 74.07]
mean_max_pad_penetration_mm: 105.94
final_mean_pad_penetration_mm: 62.75
max_com_descent_mm: 273.82
time_of_max_com_descent_s: 0.08394
final_com_descent_mm: 226.31
landing_time_s: 0.08050
final_cabin_vz: 0.5616
max_buffer_stroke_mm: [155.32, 156.67, 182.76, 201.03]
lander_kinetic_start_J: 57512.9
lander_mechanical_start_J: 103756.2
lander_mechanical_end_J: 39441.7
buffer_crush_work_J: 34587.2
soil_dissipated_J: 29392.4
soil_mechanical_gain_J: -4435.5
soil_damping_J: 2281.2
soil_friction_J: 19946.1
bond_breakage_J: 0.0
bond_break_contact_J: 0.0
boundary_absorbed_J: 2185.2
broken_bonds: 0
max_particle_overlap_ratio_sampled: 0.145
ledger_E0_J: 57512.9
ledger_E1_J: 0.0
ledger_E2_J: -6801.7
ledger_E3_J: 34587.2
ledger_E4_J: 29727.4
ledger_E4_measured_J: 29727.3
structure_strain_J: 0.00
structure_kinetic_J: 0.00
structure_damping_J: 0.00
structure_frame_work_J: 0.00
peak_structure_strain_J: 0.00
time_of_peak_structure_strain_s: 0.00000
final_ledger_closure: 6.346e-07
max_ledger_closure: 6.437e-07
final_closure: -3.622e-08
max_closure: 3.674e-08
steps: 16155
wall_s: 29.7
bed_wall_s: 1.0
stopped: no (ran to the end)
