# ARTSS default spacecraft: a geostationary communications satellite of the paper's class
# (momentum-bias three-axis control with a pitch wheel on a pivot, roll/yaw magnetic torquer,
# REAs and EHTs, Ku-band payload). Each model that runs on this spacecraft is named under
# `models`; its parameters are the section of the same name. Units are SI unless a key says so.
name: artss-geo
description: Geostationary communications satellite, momentum-bias three-axis stabilised
models: [fdm, esa, rma, ssa, hsa, ace, ryt, mwa, cps, akm]

# Flight dynamics (docs/models/fdm.md). Body axes: x roll (east on station, along velocity),
# y pitch (south, negative orbit normal), z yaw (nadir). Values are of a 1990s ~1500 kg
# (beginning of life on station) geostationary communications satellite.
fdm:
  dry_mass_kg: 830.0          # including both wheels
  propellant_kg: 670.0        # at the scenario epoch
  inertia_kgm2:               # body without wheels, about its own centre of mass
    xx: 1450.0
    yy: 290.0
    zz: 1330.0
    xy: -4.0
    xz: 8.0
    yz: 2.5
  wheels:                     # MWA1 (prime, spinning) and MWA2 (redundant), both on roll pivots
    - spin_inertia_kgm2: 0.0955   # 50 N m s at 5000 rpm
      transverse_inertia_kgm2: 0.052
      mass_kg: 7.5
      position_m: [0.30, -0.25, 0.10]
      spin_axis: [0.0, -1.0, 0.0]  # positive speed: momentum along the orbit normal
      pivot_axis: [1.0, 0.0, 0.0]
      nominal_rpm: 5000.0
      motor_torque_input: MWA.MWA1_TORQUE # net wheel torque from the MWA model [N m]
      pivot_angle_input: MWA.MWA1_PIVOT  # [deg]
    - spin_inertia_kgm2: 0.0955
      transverse_inertia_kgm2: 0.052
      mass_kg: 7.5
      position_m: [-0.30, -0.25, 0.10]
      spin_axis: [0.0, -1.0, 0.0]
      pivot_axis: [1.0, 0.0, 0.0]
      nominal_rpm: 0.0
      motor_torque_input: MWA.MWA2_TORQUE
      pivot_angle_input: MWA.MWA2_PIVOT
  srp:
    model: cannonball         # or flat_plate (area_m2, specular, diffuse, normal)
    area_m2: 28.0             # solar wings plus body
    cr: 1.3
    cop_offset_m: [0.03, 0.02, 0.06] # centre of pressure from the centre of mass (~1e-5 N m)
  gravity_file: env/egm96_n12.cof
  gravity_degree: 8
  gravity_order: 8
  igrf_file: env/igrf14.shc
  igrf_degree: 13
  orbit_step_s: 60.0          # RK4 step at geostationary radius (measured: tests/fdm)
  ephem_interval_s: 3600.0    # Sun, Moon, precession-nutation node spacing
  field_interval_s: 1.0       # Sun direction, shadow and magnetic field update period
  # Actuator inputs, summed every tick (vectors are NAME_X/_Y/_Z in body axes):
  torque_inputs: [CPS.TORQUE_B, AKM.TORQUE_B] # [N m] thrusters (torque-force table), AKM
  force_inputs: [{name: CPS.FORCE_B}, {name: AKM.FORCE_B}] # [N] torques come separately
  dipole_inputs: [RYT.DIPOLE_B]              # [A m^2] roll/yaw torquer
  mass_flow_inputs: [CPS.MASS_FLOW, AKM.MASS_FLOW] # [kg/s]

# AOCS (docs/models/aocs.md). Values of a 1990s momentum-bias GEO comsat; sources and
# assumptions are in the document.
esa:
  noise_deg: 0.015            # 1 sigma per axis (typical 0.01-0.02 deg)
  bias_roll_deg: 0.0
  bias_pitch_deg: 0.0
  fov_deg: 2.5                # linear range of the scanned chords
  sun_intrusion_deg: 12.0     # E/W scan extent: Earth radius 8.7 deg plus margin
  moon_intrusion_deg: 10.0
  resolution_deg: 0.001
  chord_deg: 4.0              # north and south scan chords
  beam_deg: 1.3               # 1 deg beam half-width + the Sun's 0.27 deg radius
rma:
  quantum_deg: 0.0001         # 0.36 arcsec per pulse
  arw_deg_rts: 0.00005        # angle random walk (0.003 deg/sqrt(h))
  drift_dph: [0.8, -0.6]      # roll, yaw stable drifts [deg/h]
  warm_drift_dph: 3.0         # at switch-on, decaying
  warm_tau_s: 900.0
  warmup_s: 180.0
ace:
  pitch_kp: 88.0              # wheel rad/s per rad: 0.02 rad/s loop, damping 0.7 (Iyy ~300)
  pitch_ki: 1.26
  pitch_filter_s: 2.0
  wheel_min_rpm: 4000.0
  wheel_max_rpm: 6000.0
  roll_filter_s: 600.0        # keeps the loop gain at nutation (0.035 rad/s) 20x down
  ryt_gain_per_deg: -125.0    # full duty at 0.008 deg of filtered roll
  ryt_pwm_period_s: 8.0
  sk_kp_nm_rad: 14.5          # 0.1 rad/s roll/yaw bandwidth during stationkeeping
  sk_kd_nms_rad: 203.0
  sk_ki_nm_rads: 0.3          # integral corner at 0.02 rad/s
  rea_torque_nm: 3.0
  rea_roll_pos: [1]
  rea_roll_neg: [2]
  rea_yaw_pos: [3]
  rea_yaw_neg: [4]
  cal_window_s: 8.0
  nutation_period_s: 180.5    # 2 pi / 0.034806 rad/s (docs/models/fdm.md)
  default_interval_s: 256
ssa:                          # transfer orbit: spin about the pitch axis (y)
  spin_axis: [0.0, 1.0, 0.0]
  ref_axis: [1.0, 0.0, 0.0]
  slit_azimuth_deg: [0.0, 180.0] # heads A and B on opposite sides
  fov_deg: 60.0               # sun angles 30..150 deg from the spin axis
  noise_deg: 0.05
hsa:
  spin_axis: [0.0, 1.0, 0.0]
  ref_axis: [1.0, 0.0, 0.0]
  cone_deg: [85.0, 95.0]      # the two telescopes straddle the spin-normal plane
  azimuth_deg: [0.0, 45.0]    # rotated 45 deg about the spin axis from each other
  slit_azimuth_deg: 0.0       # counted from SSA head A's pulse
  horizon_km: 6418.0          # CO2 layer ~40 km above the surface
ryt:
  dipole_am2: 100.0
  dipole_axis: [0.31, 0.0, 0.95] # yaw axis skewed 18 deg toward roll: yaw torque damps
mwa:
  k_t: 0.025                  # N m/A
  k_b: 0.025                  # V s/rad
  r_ohm: 3.0
  tau_s: 0.002
  a_fb: 1.0                   # V/A current feedback
  g_amp: 4.0
  k_a: 100.0
  k_c: 1.0
  k_f: 0.02                   # V s/rad
  v_bias: 0.0393              # V: nulls the speed error at 5000 rpm (friction, back-EMF)
  va_limit: 10.0              # V: ~0.12 N m at 5000 rpm
  f_v: 2.0e-5                 # N m s/rad
  t_coulomb: 0.003            # N m
  max_rpm: 6500.0
  pivot_limit_deg: 2.3
  pivot_rate_dps: 0.01
  power_on: [1, 0]
cps:
  timer_s: 11.0
  thrusters:                  # 1-12 REA (10 N, Isp 220 s), 13-16 EHT (0.4 N, Isp 300 s)
    - {position_m: [0.0, 0.3, -1.0], direction: [0, 0, 1], thrust_n: 10.0, isp_s: 220}   # 1 +roll
    - {position_m: [0.0, -0.3, -1.0], direction: [0, 0, 1], thrust_n: 10.0, isp_s: 220}  # 2 -roll
    - {position_m: [-0.3, 1.0, 0.0], direction: [0, -1, 0], thrust_n: 10.0, isp_s: 220}  # 3 +yaw
    - {position_m: [0.3, 1.0, 0.0], direction: [0, -1, 0], thrust_n: 10.0, isp_s: 220}   # 4 -yaw
    - {position_m: [-1.0, 0.05, 0.0], direction: [1, 0, 0], thrust_n: 10.0, isp_s: 220}  # 5 east
    - {position_m: [-1.0, -0.05, 0.0], direction: [1, 0, 0], thrust_n: 10.0, isp_s: 220} # 6 east
    - {position_m: [1.0, 0.05, 0.0], direction: [-1, 0, 0], thrust_n: 10.0, isp_s: 220}  # 7 west
    - {position_m: [1.0, -0.05, 0.0], direction: [-1, 0, 0], thrust_n: 10.0, isp_s: 220} # 8 west
    - {position_m: [0.0, 0.32, -1.0], direction: [0, 0, 1], thrust_n: 10.0, isp_s: 220}  # 9 +roll B
    - {position_m: [0.0, -0.32, -1.0], direction: [0, 0, 1], thrust_n: 10.0, isp_s: 220} # 10 -roll B
    - {position_m: [-0.32, 1.0, 0.0], direction: [0, -1, 0], thrust_n: 10.0, isp_s: 220} # 11 +yaw B
    - {position_m: [0.32, 1.0, 0.0], direction: [0, -1, 0], thrust_n: 10.0, isp_s: 220}  # 12 -yaw B
    - {position_m: [0.26, 1.0, 0.03], direction: [0, -1, 0], thrust_n: 0.4, isp_s: 300}  # 13 north
    - {position_m: [0.26, -1.0, 0.03], direction: [0, 1, 0], thrust_n: 0.4, isp_s: 300}  # 14 south
    - {position_m: [-0.24, 1.0, 0.03], direction: [0, -1, 0], thrust_n: 0.4, isp_s: 300} # 15 north
    - {position_m: [-0.24, -1.0, 0.03], direction: [0, 1, 0], thrust_n: 0.4, isp_s: 300} # 16 south
akm:
  thrust_n: 27000.0           # a STAR-30-class solid motor
  burn_s: 55.0
  isp_s: 292.0
  direction: [0.0, 1.0, 0.0]
  misalignment_deg: 0.25
  misalign_axis: [1.0, 0.0, 0.0]
  lever_m: [0.002, 0.0, -0.003]
  propellant_kg: 0.0          # spent: this spacecraft file is the on-station configuration
