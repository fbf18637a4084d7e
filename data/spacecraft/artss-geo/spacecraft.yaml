# ARTSS default spacecraft: a geostationary communications satellite of the paper's class
# (momentum-bias three-axis control with a pitch wheel on a pivot, roll/yaw magnetic torquer,
# REAs and EHTs, Ku-band payload). Each model that runs on this spacecraft is named under
# `models`; its parameters are the section of the same name. Units are SI unless a key says so.
name: artss-geo
description: Geostationary communications satellite, momentum-bias three-axis stabilised
models: [fdm]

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
      motor_torque_input: ""       # e.g. MWA.MWA1_TORQUE once the wheel model exists
      pivot_angle_input: ""        # e.g. MWA.MWA1_PIVOT [deg]
    - spin_inertia_kgm2: 0.0955
      transverse_inertia_kgm2: 0.052
      mass_kg: 7.5
      position_m: [-0.30, -0.25, 0.10]
      spin_axis: [0.0, -1.0, 0.0]
      pivot_axis: [1.0, 0.0, 0.0]
      nominal_rpm: 0.0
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
  torque_inputs: []           # [N m], e.g. [REA.TORQUE_B]
  force_inputs: []            # [N], e.g. [{name: AKM.FORCE_B, lever_m: [0.003, -0.002, 0.0]}]
  dipole_inputs: []           # [A m^2], e.g. [RYT.DIPOLE_B]
  mass_flow_inputs: []        # [kg/s], e.g. [REA.MASS_FLOW, AKM.MASS_FLOW]
