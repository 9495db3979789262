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
clumps: 110969
clump_union_porosity: 0.4182
clump_union_bulk_density: 797.0
particles: 221938
radius_mm: 45.0
radius_spread: 0.10
sphere_density: 1370
bed_side_m: 8.730
bed_depth_m: 1.940
margin_m: 1.940
porosity: 0.4182
bulk_density: 797.0
coordination: 3.917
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
absorbing_bulk_density: 751.7
absorbing_p_wave_speed_m_s: [86.559, 73.638, 73.638, 73.411, 73.411]
absorbing_s_wave_speed_m_s: [82.733, 71.121, 71.121, 70.925, 70.925]
first_contact_s: 0.00182
peak_leg_force_kN: 89.023
peak_leg_force_time_s: 0.01521
peak_leg_fz_kN: [82.351, 81.794, 81.404, 87.956]
peak_total_force_kN: 303.120
strut_contacts: true
peak_strut_force_kN: [0.000, 0.000, 0.000, 0.000]
peak_total_strut_force_kN: 0.000
max_strut_contact_count: 0
peak_buffer_force_kN: [50.000, 50.000, 50.000, 50.000]
max_pad_penetration_mm: [159.47, 178.22, 122.69, 119.43]
mean_max_pad_penetration_mm: 144.95
final_mean_pad_penetration_mm: 109.39
max_com_descent_mm: 284.83
time_of_max_com_descent_s: 0.08528
final_com_descent_mm: 245.23
landing_time_s: 0.08346
final_cabin_vz: 0.4523
max_buffer_stroke_mm: [174.35, 154.29, 95.67, 146.61]
lander_kinetic_start_J: 57512.9
lander_mechanical_start_J: 104311.2
lander_mechanical_end_J: 39642.9
buffer_crush_work_J: 28346.1
soil_dissipated_J: 35960.8
soil_mechanical_gain_J: -4389.1
soil_damping_J: 2343.8
soil_friction_J: 24149.7
bond_breakage_J: 0.0
bond_break_contact_J: 0.0
boundary_absorbed_J: 2149.9
broken_bonds: 0
max_particle_overlap_ratio_sampled: 0.157
ledger_E0_J: 57512.9
ledger_E1_J: 0.0
ledger_E2_J: -7155.4
ledger_E3_J: 28346.1
ledger_E4_J: 36322.1
ledger_E4_measured_J: 36322.0
structure_strain_J: 0.00
structure_kinetic_J: 0.00
structure_damping_J: 0.00
structure_frame_work_J: 0.00
peak_structure_strain_J: 0.00
time_of_peak_structure_strain_s: 0.00000
final_ledger_closure: 2.016e-06
max_ledger_closure: 2.324e-06
final_closure: -1.151e-07
max_closure: 1.327e-07
steps: 8078
wall_s: 42.7
bed_wall_s: 23.0
stopped: no (ran to the end)
