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
structures: 13
structure_mass_damping_per_s: 0
structure_stiffness_damping_s: 0
structure_exchange: implicit
threads: 16
bonds: 0
absorbing: true
fidelity: flexible
time_step_s: 1.85704e-05
step_fraction: 0.0500
absorbing_wave_speeds_from: contacts
absorbing_bulk_density: 757.1
absorbing_p_wave_speed_m_s: [86.651, 73.593, 73.593, 73.573, 73.573]
absorbing_s_wave_speed_m_s: [82.822, 71.095, 71.095, 71.079, 71.079]
first_contact_s: 0.00344
peak_leg_force_kN: 114.349
peak_leg_force_time_s: 0.03211
peak_leg_fz_kN: [108.895, 82.930, 80.929, 85.540]
peak_total_force_kN: 337.700
strut_contacts: true
peak_strut_force_kN: [0.000, 0.000, 0.000, 0.000]
peak_total_strut_force_kN: 0.000
max_strut_contact_count: 0
peak_buffer_force_kN: [50.000, 50.000, 50.000, 112.906]
max_pad_penetration_mm: [118.71, 127.03, 104.57, 76.70]
mean_max_pad_penetration_mm: 106.75
final_mean_pad_penetration_mm: 61.39
max_com_descent_mm: 275.52
time_of_max_com_descent_s: 0.08407
final_com_descent_mm: 224.68
landing_time_s: 0.08063
final_cabin_vz: 0.6247
max_buffer_stroke_mm: [158.58, 158.36, 181.71, 201.06]
lander_kinetic_start_J: 57512.9
lander_mechanical_start_J: 103756.2
lander_mechanical_end_J: 39605.3
buffer_crush_work_J: 34782.7
soil_dissipated_J: 29140.5
soil_mechanical_gain_J: -4474.2
soil_damping_J: 2224.4
soil_friction_J: 19839.8
bond_breakage_J: 0.0
bond_break_contact_J: 0.0
boundary_absorbed_J: 2191.1
broken_bonds: 0
max_particle_overlap_ratio_sampled: 0.146
ledger_E0_J: 57512.9
ledger_E1_J: 867.7
ledger_E2_J: -6586.0
ledger_E3_J: 34782.7
ledger_E4_J: 29370.7
ledger_E4_measured_J: 29472.0
structure_strain_J: 867.74
structure_kinetic_J: 52.06
structure_damping_J: 0.00
structure_frame_work_J: 922.22
peak_structure_strain_J: 1393.12
time_of_peak_structure_strain_s: 0.07662
final_ledger_closure: -1.762e-03
max_ledger_closure: 2.132e-03
final_closure: 1.006e-04
max_closure: 1.217e-04
steps: 8078
wall_s: 40.5
bed_wall_s: 1.0
stopped: no (ran to the end)
