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
clumps: 111052
clump_union_porosity: 0.4180
clump_union_bulk_density: 797.4
particles: 222104
radius_mm: 45.0
radius_spread: 0.10
sphere_density: 1370
bed_side_m: 8.730
bed_depth_m: 1.940
margin_m: 1.940
porosity: 0.4180
bulk_density: 797.4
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
absorbing_bulk_density: 750.4
absorbing_p_wave_speed_m_s: [86.596, 73.452, 73.452, 73.433, 73.433]
absorbing_s_wave_speed_m_s: [82.766, 70.960, 70.960, 70.955, 70.955]
first_contact_s: 0.00566
peak_leg_force_kN: 91.005
peak_leg_force_time_s: 0.05140
peak_leg_fz_kN: [82.425, 84.554, 84.907, 84.303]
peak_total_force_kN: 321.580
strut_contacts: true
peak_strut_force_kN: [0.000, 0.000, 0.000, 0.000]
peak_total_strut_force_kN: 0.000
max_strut_contact_count: 0
peak_buffer_force_kN: [50.000, 50.000, 50.000, 50.000]
max_pad_penetration_mm: [122.70, 152.70, 131.63, 135.26]
mean_max_pad_penetration_mm: 135.57
final_mean_pad_penetration_mm: 96.48
max_com_descent_mm: 265.06
time_of_max_com_descent_s: 0.08325
final_com_descent_mm: 214.59
landing_time_s: 0.07759
final_cabin_vz: 0.6269
max_buffer_stroke_mm: [176.40, 154.94, 172.43, 108.23]
lander_kinetic_start_J: 57512.9
lander_mechanical_start_J: 104473.7
lander_mechanical_end_J: 40316.3
buffer_crush_work_J: 30400.5
soil_dissipated_J: 33348.1
soil_mechanical_gain_J: -4702.7
soil_damping_J: 2170.8
soil_friction_J: 21403.1
bond_breakage_J: 0.0
bond_break_contact_J: 0.0
boundary_absorbed_J: 2371.3
broken_bonds: 0
max_particle_overlap_ratio_sampled: 0.201
ledger_E0_J: 57512.9
ledger_E1_J: 0.0
ledger_E2_J: -6644.5
ledger_E3_J: 30400.5
ledger_E4_J: 33756.9
ledger_E4_measured_J: 33756.9
structure_strain_J: 0.00
structure_kinetic_J: 0.00
structure_damping_J: 0.00
structure_frame_work_J: 0.00
peak_structure_strain_J: 0.00
time_of_peak_structure_strain_s: 0.00000
final_ledger_closure: 4.555e-07
max_ledger_closure: 1.902e-06
final_closure: -2.601e-08
max_closure: 1.086e-07
steps: 8078
wall_s: 22.1
bed_wall_s: 1.0
stopped: no (ran to the end)
