# ARTSS default spacecraft: a geostationary communications satellite of the paper's class
# (momentum-bias three-axis control with a pitch wheel on a pivot, roll/yaw magnetic torquer,
# REAs and EHTs, Ku-band payload). Each model that runs on this spacecraft is named under
# `models`; its parameters are the section of the same name. Units are SI unless a key says so.
name: artss-geo
description: Geostationary communications satellite, momentum-bias three-axis stabilised
models: [fdm, esa, rma, ssa, hsa, ace, toc, ryt, mwa, cps, akm, eps, thermal, tcrs, payload, link]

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
  mass_flow_inputs: [CPS.MASS_FLOW]          # hydrazine [kg/s]
  akm_mass_flow_input: AKM.MASS_FLOW         # AKM grain [kg/s]
  # Launch and early orbit phase (docs/leop.md). A scenario naming `initial.fdm.mass_set` flies
  # these configurations; without one, the fixed values above (on station) hold as before.
  # Inertias: dry body without wheels about its own centre of mass; the propellant terms are
  # inertia per kg of hydrazine (two tanks beside the central cylinder) and of AKM grain (in the
  # cylinder, near the centre of mass), so that propellant use moves mass and inertia. The spin
  # axis in transfer orbit is pitch (y), the major axis while stowed.
  burnout_input: AKM.BURNT_OUT               # switches to `burnout` (the spent case separates)
  deploy_input: EPS.SA.DEPLOYED              # switches to `deployed` (momentum kept)
  mass_sets:
    - name: transfer                         # arrays stowed, AKM loaded, on the launcher adapter
      dry_mass_kg: 885.0                     # 830 kg plus the 55 kg AKM case
      inertia_kgm2: {xx: 620.0, yy: 780.0, zz: 600.0, xy: -2.0, xz: 4.0, yz: 1.5}
      propellant_inertia_m2: {xx: 0.16, yy: 0.25, zz: 0.16}
      akm_inertia_m2: {xx: 0.11, yy: 0.08, zz: 0.11}
      damper_tau_s: 120.0                    # passive fluid nutation damper (data sheet value)
    - name: burnout                          # after AKM burn-out: case separated
      dry_mass_kg: 830.0
      inertia_kgm2: {xx: 575.0, yy: 770.0, zz: 555.0, xy: -2.0, xz: 4.0, yz: 1.5}
      propellant_inertia_m2: {xx: 0.16, yy: 0.25, zz: 0.16}
      damper_tau_s: 120.0
    - name: deployed                         # arrays deployed: the on-station values above less
      dry_mass_kg: 830.0                     # their 670 kg of hydrazine
      inertia_kgm2: {xx: 1342.8, yy: 122.5, zz: 1222.8, xy: -4.0, xz: 8.0, yz: 2.5}
      propellant_inertia_m2: {xx: 0.16, yy: 0.25, zz: 0.16}
      damper_tau_s: 0.0                      # on station the ACE damps the nutation
  drag:                                      # below 1000 km only (transfer-orbit perigee)
    area_m2: 6.0                             # stowed cross-section (one value for all sets)
    cd: 2.2
    atmosphere_file: env/atmosphere_exp.txt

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
  power_w: 6.0                # scanning IR Earth sensor, both heads (typical 5-8 W)
rma:
  quantum_deg: 0.0001         # 0.36 arcsec per pulse
  arw_deg_rts: 0.00005        # angle random walk (0.003 deg/sqrt(h))
  drift_dph: [0.8, -0.6]      # roll, yaw stable drifts [deg/h]
  warm_drift_dph: 3.0         # at switch-on, decaying
  warm_tau_s: 900.0
  warmup_s: 180.0
  power_w: 12.0               # per gyro on: spin motor, heater, electronics (typical 10-15 W)
ace:
  pitch_kp: 88.0              # wheel rad/s per rad: 0.02 rad/s loop, damping 0.7 (Iyy ~300)
  pitch_ki: 1.26
  pitch_filter_s: 2.0
  wheel_min_rpm: 4000.0
  wheel_max_rpm: 6000.0
  roll_filter_s: 600.0        # keeps the loop gain at nutation (0.035 rad/s) 20x down
  ryt_gain_per_deg: -125.0    # full duty at 0.008 deg of filtered roll
  ryt_pwm_period_s: 8.0
  nutation_gain_s: 30.0       # s of nutation roll rate added to the roll: ~1/w_n, full duty
                              # from 0.008 deg of nutation (docs/models/aocs.md)
  sk_kp_nm_rad: 14.5          # 0.1 rad/s roll/yaw bandwidth during stationkeeping
  sk_kd_nms_rad: 203.0
  sk_ki_nm_rads: 0.3          # integral corner at 0.02 rad/s
  rea_torque_nm: 3.0
  rea_roll_pos: [1]
  rea_roll_neg: [2]
  rea_yaw_pos: [3]
  rea_yaw_neg: [4]
  cal_window_s: 8.0
  nutation_period_s: 174.7    # 2 pi sqrt(Ix Iz) / h on station: Ix 1451.2, Iz 1332.4 kg m^2
                              # with the wheels, h 50.0 N m s (tests/aocs/test_aocs_nutation.c)
  default_interval_s: 256
  acq_confirm_s: 2.0          # Earth acquisition (LEOP, docs/leop.md): ESA valid this long
  acq_timeout_s: 10800.0      # no Earth in 3 h: failure reported (two turns at the 0.05 deg/s scan)
  capture_deg: 0.2            # pitch capture: within 0.2 deg ...
  capture_s: 120.0            # ... for 2 minutes, then normal mode
  power_w: 40.0               # control electronics, redundant processor on (typical 30-50 W)
ssa:                          # transfer orbit: spin about the pitch axis (y)
  spin_axis: [0.0, 1.0, 0.0]
  ref_axis: [1.0, 0.0, 0.0]
  slit_azimuth_deg: [0.0, 180.0] # heads A and B on opposite sides
  fov_deg: 60.0               # sun angles 30..150 deg from the spin axis
  noise_deg: 0.05
  power_w: 1.0                # two slit heads and their electronics (~0.5 W each); no switch
hsa:
  spin_axis: [0.0, 1.0, 0.0]
  ref_axis: [1.0, 0.0, 0.0]
  cone_deg: [85.0, 95.0]      # the two telescopes straddle the spin-normal plane
  azimuth_deg: [0.0, 45.0]    # rotated 45 deg about the spin axis from each other
  slit_azimuth_deg: 0.0       # counted from SSA head A's pulse
  horizon_km: 6418.0          # CO2 layer ~40 km above the surface
  power_w: 3.0                # two bolometer telescopes and electronics; no switch
ryt:
  dipole_am2: 100.0
  dipole_axis: [0.31, 0.0, 0.95] # yaw axis skewed 18 deg toward roll: yaw torque damps
  power_w: 2.0                # drive electronics while on
  coil_w: 6.0                 # coil energised (100 A m^2 torque rod: typical 5-8 W)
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
  spinup_rate_rpm_s: 5.0      # spin-up mode (dual-spin turn): 0 to 5000 rpm in 1000 s, 0.05 N m
  power_on: [1, 0]
  power_w: 8.0                # drive electronics of one wheel while on (typical 5-10 W)
  drive_efficiency: 0.85      # motor electrical power / bus power of the power amplifier
toc:                          # ACE transfer-orbit control (docs/leop.md)
  max_width_ms: 500.0
  max_count: 2000
  min_period_s: 0.5           # 120 rpm
  max_period_s: 150.0         # 0.4 rpm (the despin before the dual-spin turn)
  spin_up_reas: [13, 14]      # +pitch couple (cps.thrusters): spin up
  spin_down_reas: [15, 16]    # -pitch couple: spin down
  spin_width_ms: 500.0        # one pulse every other spin: 0.1 rpm at 20 N m on ~1000 kg m^2
  spin_deadband_rpm: 0.05     # no manoeuvre for less than half a pulse
cps:
  timer_s: 11.0
  sync_mask_input: TOC.REA_MASK # REAs the transfer-orbit control pulses, every 10 ms
  valve_w: 9.0                # one open REA flow-control valve (typical 8-10 W); EHTs: eps
  # 1-16 REA (10 N, Isp 220 s), 17-20 EHT (0.4 N, Isp 300 s). REAs 13-16 are the spin-control
  # couples of the transfer orbit: tangential on the +-x faces at the centre of mass height, so a
  # pair gives 20 N m about pitch (the spin axis) and no net force (docs/leop.md).
  thrusters:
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
    - {position_m: [1.0, 0.0, 0.0], direction: [0, 0, -1], thrust_n: 10.0, isp_s: 220}  # 13 +pitch (spin up)
    - {position_m: [-1.0, 0.0, 0.0], direction: [0, 0, 1], thrust_n: 10.0, isp_s: 220}  # 14 +pitch (spin up)
    - {position_m: [1.0, 0.0, 0.0], direction: [0, 0, 1], thrust_n: 10.0, isp_s: 220}   # 15 -pitch (spin down)
    - {position_m: [-1.0, 0.0, 0.0], direction: [0, 0, -1], thrust_n: 10.0, isp_s: 220} # 16 -pitch (spin down)
    - {position_m: [0.26, 1.0, 0.03], direction: [0, -1, 0], thrust_n: 0.4, isp_s: 300}  # 17 north
    - {position_m: [0.26, -1.0, 0.03], direction: [0, 1, 0], thrust_n: 0.4, isp_s: 300}  # 18 south
    - {position_m: [-0.24, 1.0, 0.03], direction: [0, -1, 0], thrust_n: 0.4, isp_s: 300} # 19 north
    - {position_m: [-0.24, -1.0, 0.03], direction: [0, 1, 0], thrust_n: 0.4, isp_s: 300} # 20 south
akm:                          # a STAR-37-class solid motor (docs/leop.md)
  # Thrust-time profile from ignition (linear between points): ignition rise, a progressive
  # then regressive grain, tail-off. Total impulse 3.124 MN s: 1091 kg of grain at Isp 292 s.
  thrust_profile:
    - {t_s: 0.0, thrust_n: 0.0}
    - {t_s: 0.5, thrust_n: 40100.0}
    - {t_s: 5.0, thrust_n: 44300.0}
    - {t_s: 20.0, thrust_n: 48600.0}
    - {t_s: 40.0, thrust_n: 50700.0}
    - {t_s: 55.0, thrust_n: 47500.0}
    - {t_s: 62.0, thrust_n: 42200.0}
    - {t_s: 66.0, thrust_n: 21100.0}
    - {t_s: 70.0, thrust_n: 5300.0}
    - {t_s: 72.0, thrust_n: 0.0}
  isp_s: 292.0
  direction: [0.0, 1.0, 0.0]  # along the transfer-orbit spin axis (pitch)
  misalignment_deg: 0.25
  misalign_axis: [1.0, 0.0, 0.0]
  lever_m: [0.002, 0.0, -0.003]
  fire_window_deg: 20.0       # an apogee pass begins 20 deg of true anomaly before apogee
  # The grain loaded is the FDM's (initial.fdm.akm_propellant_kg with a mass set); without one
  # (on station) the motor is spent.

# --- EPS, thermal, TC&R, payload (issue 7) ------------------------------------------------------
# Electrical power (docs/models/eps.md): unregulated bus, shunt-regulated at bus_voltage_v in
# sunlight, battery on the bus through the discharge diode in eclipse. Sized for ~770 W of load:
# 48 strings give ~1.3 kW at 41 degC after 3 years; a 50 Ah NiH2 battery of 27 cells sees ~55 %
# depth of discharge in the longest (72 min) eclipse.
eps:
  solar_array:
    strings: 48
    string_current_a: 0.70      # per string at 1 AU, normal incidence, 28 degC, BOL
    ref_temp_c: 28.0
    temp_coeff_per_c: -0.002    # relative current change per degC at the operating voltage
    degradation_per_year: 0.02
    years_in_orbit: 3.0
    # Transfer orbit: each wing (3 panels of 8 strings) is folded against its North/South face
    # with its outer panel's cells facing outward along -y (North wing) or +y (South wing). On
    # the spin about pitch (y) their incidence is constant, |cos| of the Sun's angle from the
    # spin axis, and only the wing on the Sun's side is lit (one-sided panels): 8 of the 48
    # strings, about 110 W at the 58 deg sun angle before the AKM burn and 85 W on the orbit
    # normal (docs/leop.md, "Power").
    stowed_panels:
      - {normal: [0.0, -1.0, 0.0], strings: 8}  # North wing's outer panel
      - {normal: [0.0, 1.0, 0.0], strings: 8}   # South wing's outer panel
    drive_axis: [0.0, 1.0, 0.0] # the solar array drive turns the wings about pitch
    drive_rate_dps: 0.1
    temp_input: THM.SOLAR_ARRAY.TEMP
    nominal_temp_c: 40.0
  battery:
    cells: 27
    capacity_ah: 50.0
    ocv_table:                  # NiH2 open-circuit cell voltage at 10 degC
      - {soc: 0.0, volt_v: 0.90}  # the knee of a deep discharge
      - {soc: 0.05, volt_v: 1.15}
      - {soc: 0.1, volt_v: 1.20}
      - {soc: 0.3, volt_v: 1.24}
      - {soc: 0.5, volt_v: 1.26}
      - {soc: 0.7, volt_v: 1.29}
      - {soc: 0.9, volt_v: 1.34}
      - {soc: 1.0, volt_v: 1.42}
    resistance_ohm_per_cell: 0.002
    temp_coeff_v_per_c: -0.0010
    ref_temp_c: 10.0
    charge_efficiency: 0.85
    max_charge_a: 5.0           # C/10; also the pull-up rate after reconditioning
    trickle_a: 0.8              # about C/60
    full_soc: 0.995
    recharge_soc: 0.97
    self_discharge_per_day: 0.05
    temp_input: THM.BATTERY.TEMP
    nominal_temp_c: 5.0
    recond_resistor_ohm: 3.0
    recond_end_v_per_cell: 1.0
  bus_voltage_v: 42.0
  discharge_diode_v: 0.8
  # Platform units no model declares, on in every phase: the command and data handling unit
  # (20 W), the PCU/PSE's own electronics (15 W), distribution and harness losses (10 W), the
  # deployment, pyro and heater control electronics (5 W). History: 250 W before the AOCS units
  # published their draw (their on-station mean is 70.4 W: ESA 6, SSA 1, HSA 3, ACE 40, RYT 3.1,
  # MWA1 17.3), then 180 W, of which 130 W was payload equipment that is off in the transfer
  # orbit; that share is now payload.equipment_power_w (PLD.EQUIPMENT.POWER, below), so the
  # on-station mean bus load is unchanged (docs/models/eps.md, "The on-station budget") and the
  # transfer-orbit load drops by it (docs/leop.md, "Power").
  base_load_w: 50.0
  # Pool entries [W] summed as the bus load: heaters, TC&R, payload and every AOCS unit.
  loads: [THM.HEATER_POWER, TCRS.POWER, PLD.POWER, PLD.EQUIPMENT.POWER, ESA.POWER, RMA.POWER,
          SSA.POWER, HSA.POWER, ACE.POWER, RYT.POWER, MWA.MWA1_POWER, MWA.MWA2_POWER, CPS.POWER]
  eht_firing_input: CPS.EHT_MASK # EHTs firing (bits of 17-20, > 0.5 = firing): EHT mode by itself
  eht_power_input: ""           # e.g. AOCS.EHT.POWER [W]; "" = eht_power_w while in EHT mode
  eht_power_w: 600.0            # one EHT pair
  # Undervoltage protection of the PCU (docs/models/eps.md, "Undervoltage load shedding"): a
  # group whose threshold the bus stays below for confirm_s is shed, its line opened; the models
  # on it (their shed_input: EPS.SHED.<name>) switch their units off. Restored only by
  # EPS_SHED_RESTORE N, refused below restore_v (36 V: the array carries the bus again, or the
  # battery is nearly full). In an eclipse at full load (23 A) the bus is 32.0 V at 50 % depth of
  # discharge and 30.4 V at 90 %; the payload goes first, at about 91 % (the knee of the NiH2
  # curve), the non-essential heaters and the redundant TC&R units as the knee goes on.
  shedding:
    confirm_s: 10.0
    groups:
      - {name: PAYLOAD, below_v: 30.0, restore_v: 36.0}  # receivers, TWTAs, payload equipment
      - {name: HEATERS, below_v: 29.0, restore_v: 36.0}  # South panel and Earth deck heaters
      - {name: TCR, below_v: 28.5, restore_v: 36.0}      # RX2, CMD_DEC2 (redundant)

# Thermal (docs/models/thermal.md). Temperatures in degC; nodes are lumps of the structure.
thermal:
  # NORTH_PANEL internal_w is the base load (eps.base_load_w, all of it ends as heat there); the
  # AOCS units and the payload equipment (PLD.EQUIPMENT.POWER) add theirs through `dissipation`
  # below.
  nodes:
    - {name: SOLAR_ARRAY, capacity_j_per_k: 30000, radiator_area_m2: 40.0, emissivity: 0.80,
       solar_area_m2: 20.0, absorptivity: 0.65, track_axis: [0.0, 1.0, 0.0], initial_c: 40.0}
    - {name: NORTH_PANEL, capacity_j_per_k: 80000, radiator_area_m2: 0.85, emissivity: 0.80,
       solar_area_m2: 0.85, absorptivity: 0.10, normal: [0.0, -1.0, 0.0], internal_w: 50.0,
       dissipation_input: TCRS.POWER, initial_c: 20.0}
    - {name: SOUTH_PANEL, capacity_j_per_k: 60000, radiator_area_m2: 0.80, emissivity: 0.80,
       solar_area_m2: 0.80, absorptivity: 0.10, normal: [0.0, 1.0, 0.0], internal_w: 30.0,
       dissipation_input: PLD.HEAT, initial_c: 20.0}
    - {name: BATTERY, capacity_j_per_k: 60000, radiator_area_m2: 0.15, emissivity: 0.80,
       dissipation_input: EPS.BATT.HEAT, initial_c: 5.0}
    - {name: PROP_TANK, capacity_j_per_k: 2000000, radiator_area_m2: 0.0, emissivity: 0.0,
       initial_c: 15.0}
    - {name: EARTH_DECK, capacity_j_per_k: 40000, radiator_area_m2: 2.5, emissivity: 0.30,
       solar_area_m2: 2.5, absorptivity: 0.30, normal: [0.0, 0.0, 1.0], initial_c: 0.0}
  links:
    - {a: SOLAR_ARRAY, b: NORTH_PANEL, conductance_w_per_k: 0.1}
    - {a: NORTH_PANEL, b: SOUTH_PANEL, conductance_w_per_k: 2.0}
    - {a: BATTERY, b: NORTH_PANEL, conductance_w_per_k: 1.5}
    - {a: PROP_TANK, b: NORTH_PANEL, conductance_w_per_k: 2.0}
    - {a: PROP_TANK, b: SOUTH_PANEL, conductance_w_per_k: 2.0}
    - {a: EARTH_DECK, b: NORTH_PANEL, conductance_w_per_k: 1.0}
    - {a: EARTH_DECK, b: SOUTH_PANEL, conductance_w_per_k: 1.0}
  heaters:                      # numbered from 1 in this order (THM_HTR_ENA / THM_HTR_DIS)
    - {name: BATT_A, node: BATTERY, power_w: 20.0, on_below_c: 3.0, off_above_c: 8.0, hcu: 0,
       enabled: true}
    - {name: BATT_B, node: BATTERY, power_w: 20.0, on_below_c: 3.0, off_above_c: 8.0, hcu: 1,
       enabled: true}
    - {name: TANK, node: PROP_TANK, power_w: 15.0, on_below_c: 10.0, off_above_c: 15.0, hcu: 0,
       enabled: true}
    - {name: SOUTH, node: SOUTH_PANEL, power_w: 30.0, on_below_c: -10.0, off_above_c: -5.0,
       hcu: 1, enabled: true, shed_input: EPS.SHED.HEATERS}
    - {name: EARTH, node: EARTH_DECK, power_w: 20.0, on_below_c: -20.0, off_above_c: -15.0,
       hcu: 1, enabled: true, shed_input: EPS.SHED.HEATERS}
  # Each unit's electrical draw [W, pool entry] heats the node it is mounted on
  # (docs/models/thermal.md): the Earth-pointing sensors on the Earth deck, the AOCS electronics,
  # gyros, wheels, torquer and REA valve drivers on the North (platform) panel.
  dissipation:
    - {input: ESA.POWER, node: EARTH_DECK}
    - {input: SSA.POWER, node: EARTH_DECK}
    - {input: HSA.POWER, node: EARTH_DECK}
    - {input: ACE.POWER, node: NORTH_PANEL}
    - {input: RMA.POWER, node: NORTH_PANEL}
    - {input: RYT.POWER, node: NORTH_PANEL}
    - {input: MWA.MWA1_POWER, node: NORTH_PANEL}
    - {input: MWA.MWA2_POWER, node: NORTH_PANEL}
    - {input: CPS.POWER, node: NORTH_PANEL}
    # The payload equipment shares the North panel (the TWTAs and receivers, PLD.HEAT, are on the
    # South one): where its heat was while it was part of the base load.
    - {input: PLD.EQUIPMENT.POWER, node: NORTH_PANEL}
  heater_control_units: 2       # hcu 0 = HCU1, 1 = HCU2
  open_thermistor_c: -150.0     # an open thermistor reads the bottom of its range

# TC&R switching (docs/models/tcrs.md); units numbered from 1 in this order.
tcrs:
  units:
    - {name: RX1, power_w: 5.0, on: true, essential: true}
    - {name: RX2, power_w: 5.0, on: true, shed_input: EPS.SHED.TCR}
    - {name: CMD_DEC1, power_w: 1.5, on: true, essential: true}
    - {name: CMD_DEC2, power_w: 1.5, on: true, shed_input: EPS.SHED.TCR}
    - {name: TX1, power_w: 18.0, on: true}
    - {name: TX2, power_w: 18.0, on: false}
    - {name: BEACON1, power_w: 6.0, on: true}
    - {name: BEACON2, power_w: 6.0, on: false}

# Ku-band payload (docs/models/payload.md): 2 receivers, 4 channels with 50 W TWTAs.
payload:
  receivers: 2
  channels: 4
  receiver_power_w: 12.0
  # The payload units the model does not switch one by one, powered with the payload (while a
  # receiver is on; off in the transfer orbit): the four linearised channel amplifiers (4 x 8 W),
  # the payload control and telemetry interface (10 W), the frequency generator and redundancy
  # switch drivers (8 W), the input and output multiplexers' thermal control (30 W), the
  # distribution and harness losses of the payload's 565 W (about 5 %: 30 W), the TWTA EPCs'
  # housekeeping supplies (4 x 5 W). 130 W: the payload's share of the old 180 W base load
  # (eps.base_load_w), with which the payload is 76 % of the on-station load (typical of a
  # communications satellite); a split chosen, not measured on a real spacecraft.
  equipment_power_w: 130.0
  twta_sat_rf_w: 50.0
  twta_efficiency: 0.55         # RF out / (DC in - idle)
  twta_idle_w: 15.0
  gain_steps: 16                # 0..15, the top step saturates the tube
  gain_step_db: 1.0
  twta_thermal_r_k_per_w: 0.25  # tube over baseplate, per dissipated watt
  twta_tau_s: 600.0
  baseplate_input: THM.SOUTH_PANEL.TEMP
  baseplate_c: 20.0
  shed_input: EPS.SHED.PAYLOAD  # the PCU's undervoltage protection opens the payload's line
  link_timeout_s: 1.5           # wall-clock time without a valid reply: link lost
  poll_interval_s: 0.2          # wall-clock status poll period
