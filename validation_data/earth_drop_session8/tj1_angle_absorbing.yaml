backend: cpu-reference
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
clumps: 20427
clump_union_porosity: 0.4237
clump_union_bulk_density: 789.5
grains: 20427
grain_porosity: 0.4237
grain_bulk_density: 789.5
grain_coordination: 6.523
grain_core_coordination: 6.984
grain_rattler_fraction: 0.0037
particles: 40854
radius_mm: 45.0
radius_spread: 0.10
sphere_density: 1370
bed_side_m: 5.850
bed_depth_m: 0.800
margin_m: 0.500
porosity: 0.4237
bulk_density: 789.5
coordination: 3.710
stage1_stroke_m: 0.200
structures: 0
structure_mass_damping_per_s: 0
structure_stiffness_damping_s: 0
structure_exchange: none
threads: 2
bonds: 0
absorbing: true
fidelity: rigid_with_buffers
time_step_s: 1.85704e-05
step_fraction: 0.0500
absorbing_wave_speeds_from: contacts
absorbing_bulk_density: 704.9
absorbing_p_wave_speed_m_s: [73.528, 64.343, 64.343, 64.140, 64.140]
absorbing_s_wave_speed_m_s: [70.337, 62.099, 62.099, 61.897, 61.897]
first_contact_s: 0.00230
peak_leg_force_kN: 95.797
peak_leg_force_time_s: 0.01816
peak_leg_fz_kN: [81.752, 93.259, 85.644, 81.887]
peak_total_force_kN: 321.901
strut_contacts: true
peak_strut_force_kN: [0.000, 0.000, 0.000, 0.000]
peak_total_strut_force_kN: 0.000
max_strut_contact_count: 0
peak_buffer_force_kN: [50.000, 50.000, 50.000, 50.000]
max_pad_penetration_mm: [173.78, 114.35, 141.24, 121.98]
mean_max_pad_penetration_mm: 137.84
final_mean_pad_penetration_mm: 94.82
max_com_descent_mm: 268.65
time_of_max_com_descent_s: 0.07959
final_com_descent_mm: 218.53
landing_time_s: 0.07729
final_cabin_vz: 0.5389
max_buffer_stroke_mm: [116.12, 137.61, 146.65, 115.58]
lander_kinetic_start_J: 57512.9
lander_mechanical_start_J: 104014.2
lander_mechanical_end_J: 40115.5
buffer_crush_work_J: 25597.5
soil_dissipated_J: 37866.3
soil_mechanical_gain_J: -1220.4
soil_damping_J: 1760.3
soil_friction_J: 20584.8
bond_breakage_J: 0.0
bond_break_contact_J: 0.0
boundary_absorbed_J: 8018.0
broken_bonds: 0
max_particle_overlap_ratio_sampled: 0.164
ledger_E0_J: 57512.9
ledger_E1_J: 0.0
ledger_E2_J: -6385.9
ledger_E3_J: 25597.5
ledger_E4_J: 38301.2
ledger_E4_measured_J: 38301.2
structure_strain_J: 0.00
structure_kinetic_J: 0.00
structure_damping_J: 0.00
structure_frame_work_J: 0.00
peak_structure_strain_J: 0.00
time_of_peak_structure_strain_s: 0.00000
final_ledger_closure: 8.056e-07
max_ledger_closure: 8.764e-07
final_closure: -2.209e-06
max_closure: 2.403e-06
steps: 8078
wall_s: 640.3
bed_wall_s: 0.3
box_face_outward_displacement_mean_mm: [7.341, 2.350, 1.958, 1.981, 2.383]
box_face_outward_displacement_max_mm: [67.336, 15.167, 16.643, 10.044, 12.146]
stopped: no (ran to the end)
