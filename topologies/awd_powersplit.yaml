name: awd_powersplit
description: >-
  Two driven axles: the 2022 Prius's input power split on the front axle and an electric rear
  axle, Toyota's MGR (40 kW, 120 N m, 10.781), the layout of the Prius AWD-e and the RAV4
  Hybrid. The body's demand is at the road (demand_port road); a wheel joins it to each axle,
  and the optimiser splits the tractive force between them. The service brakes act at the
  road. A design example, not a validated car: the test mass is the Prius's plus the rear
  module's 41.1 kg, and the driven inertia is all four wheels'.
instances:
  body:
    component: body_prius_2022
    overrides: {demand_port: road, test_mass_kg: 1571.974, driven_inertia_kg_m2: 3.26, driven_axle_load_fraction: 1.0}
  front: {component: wheel_prius_2022}
  rear: {component: wheel_prius_2022}
  brake: {component: friction_brake, overrides: {brake_port: road}}
  fd: {component: final_drive_toyota_p610}
  ice: {component: engine_toyota_2zr_fxe}
  psd: {component: planetary_78_30}
  gen: {component: generator_toyota_p610_mg1}
  red: {component: reduction_toyota_p610_mg2}
  em: {component: motor_toyota_p610_mg2}
  rfd: {component: reduction_toyota_mgr_rear}
  mgr: {component: motor_toyota_mgr_40kw}
  bat: {component: battery_nimh_6_5ah}
nodes:
  translational:
    - [body.road, front.tread, rear.tread, brake.road]
  rotational:
    - [front.axle, fd.axle]
    - [fd.shaft, red.axle, psd.ring]
    - [red.shaft, em.shaft]
    - [ice.shaft, psd.carrier]
    - [gen.shaft, psd.sun]
    - [rear.axle, rfd.axle]
    - [rfd.shaft, mgr.shaft]
  electrical:
    - {name: bus, ports: [em.terminal, gen.terminal, mgr.terminal, bat.terminal, body.accessory]}
controls:
  # Two final drives whose axles carry no demand of their own: each one's direction of power
  # flow is a choice (x 4), so coarser grids keep the table within the default memory limit
  # of 2 GB on every shipped cycle (15,120 distinct combinations of 27,216 on these grids;
  # 0.79 GB on UDDS, 1.04 GB on WLTC).
  ice.shaft.torque: 9
  ice.shaft.speed: 9
  em.shaft.torque: 7
