backend: cuda-double (NVIDIA H100 80GB HBM3, CUDA Graphs)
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
clumps: 110395
clump_union_porosity: 0.4177
clump_union_bulk_density: 797.8
particles: 220790
radius_mm: 45.0
radius_spread: 0.10
sphere_density: 1370
bed_side_m: 8.730
bed_depth_m: 1.940
margin_m: 1.940
porosity: 0.4177
bulk_density: 797.8
coordination: 3.914
stage1_stroke_m: 0.200
structures: 0
structure_mass_damping_per_s: 0
structure_stiffness_damping_s: 0
structure_exchange: none
threads: 1
bonds: 0
absorbing: true
fidelity: rigid_with_buffers
time_step_s: 1.85705e-05
step_fraction: 0.0500
absorbing_wave_speeds_from: contacts
absorbing_bulk_density: 759.9
absorbing_p_wave_speed_m_s: [86.755, 73.467, 73.467, 73.661, 73.661]
absorbing_s_wave_speed_m_s: [82.920, 70.989, 70.989, 71.160, 71.160]
first_contact_s: 0.00279
peak_leg_force_kN: 107.325
peak_leg_force_time_s: 0.07272
peak_leg_fz_kN: [88.204, 77.532, 95.223, 107.142]
peak_total_force_kN: 308.169
strut_contacts: true
peak_strut_force_kN: [0.000, 0.000, 0.000, 0.000]
peak_total_strut_force_kN: 0.000
max_strut_contact_count: 0
peak_buffer_force_kN: [50.000, 50.000, 50.000, 193.398]
max_pad_penetration_mm: [124.12, 130.35, 136.64, 142.34]
mean_max_pad_penetration_mm: 133.36
final_mean_pad_penetration_mm: 84.14
max_com_descent_mm: 278.54
time_of_max_com_descent_s: 0.08450
final_com_descent_mm: 228.62
landing_time_s: 0.08173
final_cabin_vz: 0.6354
max_buffer_stroke_mm: [133.78, 78.83, 193.09, 201.14]
lander_kinetic_start_J: 57512.9
lander_mechanical_start_J: 103293.2
lander_mechanical_end_J: 39171.7
buffer_crush_work_J: 30134.9
soil_dissipated_J: 33612.9
soil_mechanical_gain_J: -4367.0
soil_damping_J: 2274.4
soil_friction_J: 22991.5
bond_breakage_J: 0.0
bond_break_contact_J: 0.0
boundary_absorbed_J: 2149.2
broken_bonds: 0
max_particle_overlap_ratio_sampled: 0.180
ledger_E0_J: 57512.9
ledger_E1_J: 0.0
ledger_E2_J: -6608.6
ledger_E3_J: 30134.9
ledger_E4_J: 33986.6
ledger_E4_measured_J: 33986.5
structure_strain_J: 0.00
structure_kinetic_J: 0.00
structure_damping_J: 0.00
structure_frame_work_J: 0.00
peak_structure_strain_J: 0.00
time_of_peak_structure_strain_s: 0.00000
final_ledger_closure: 1.936e-06
max_ledger_closure: 3.646e-06
final_closure: -1.104e-07
max_closure: 2.079e-07
steps: 8078
wall_s: 42.1
bed_wall_s: 22.7
stopped: no (ran to the end)
