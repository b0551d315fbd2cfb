# Fuzz seed: a robot file that sets every key of docs/file-formats.md section 3.
kind: robot
name: competition_every_key
preset: competition
body:
  radius_cm: 2.5
  wall_thickness_mm: 0.05
  length_max_m: 10
  pressure_max_kpa: 14
  steering_pressure_max_kpa: 14
  tape_mass_per_length_kgpm: 0.001
  accessory_mass_per_length_kgpm: 0
  material: {name: ldpe, density_kgpm3: 920, youngs_modulus_mpa: 200}
actuators:
  radius_cm: 0.8
  angles_deg: [90, 210, 330]
  pouch_length_cm: 5
  pouch_theta_min_deg: 5
tip_cap: {present: false, inner_diameter_cm: 5, length_cm: 10, mass_g: 20, wall_thickness_mm: 3, nose_length_cm: 7}
discretisation: {link_length_cm: 2.5, joint_damping_nms_per_rad: 0.01, torsion_stiffness_nm_per_rad: 0.1}
base_station:
  variant: standard
  base_volume_m3: 0.001
  compressor: {free_air_flow_m3ps: 0.0005, flow_drop_at_cutout: 0.3, tank_volume_m3: 0.004, cut_in_kpa: 500, cut_out_kpa: 800}
  regulator: {time_constant_s: 0.2, proportional_band_kpa: 5}
  body_tube: {length_m: 2, diameter_mm: 6, dead_volume_m3: 0}
  actuator_tube: {length_m: 2, diameter_mm: 4, dead_volume_m3: 0}
  leak: {diameter_mm: 0.5, discharge_coefficient: 0.6}
  motor: {resistance_ohm: 2, torque_constant_nmpa: 0.02, gear_ratio: 30, coulomb_nm: 0.001, viscous_nmspr: 0.0001, inertia_kgm2: 0.00001, encoder_counts_per_motor_rev: 48}
  spool: {hub_radius_cm: 2, tube_thickness_mm: 0.1, string_thickness_mm: 1}
  growth: {yield_kpa: 2, fluidity_mpspa: 0.0001, capstan_mu: 0.3, tail_drag_npm: 0.1, inversion_loss_n: 0.5}
controller:
  dt_ms: 10
  adc_max_count: 1023
  r_p0_count: 0
  p_max_body_kpa: 14
  r_m0_count: 0
  k_p_v_per_radps: 0.4
  k_i_v_per_rad: 0.1
  friction_cancel_v: 0.2
  backdrive_rule_enabled: true
  supply_v: 12
  pwm_quantize: true
  pwm_bits: 8
  joystick_length_cm: 10
  tip_gain: 1
  p_max_steer_kpa: 14
  redundancy_method: closed_form
  redundancy_tol_kpa: 0.01
  redundancy_max_iter: 50
