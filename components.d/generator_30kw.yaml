name: generator_30kw
type: electric_machine
description: PM generator scaled to the thesis's 30 kW MG1 (Table 3.1)
parameters:
  efficiency_map:
    speeds_rpm: [-5500.0, -4000.0, -3500.0, -3000.0, -2500.0, -2000.0, -1500.0, -1000.0, -500.0, 0.0, 500.0, 1000.0, 1500.0, 2000.0, 2500.0, 3000.0, 3500.0, 4000.0, 5500.0]
    torques_nm: [-55.0, -45.0, -35.0, -25.0, -15.0, -5.0, 0.0, 5.0, 15.0, 25.0, 35.0, 45.0, 55.0]
    efficiency:
    - [0.836, 0.8455, 0.855, 0.8645, 0.855, 0.7505, 0.7505, 0.7505, 0.855, 0.8645, 0.855, 0.8455, 0.836]
    - [0.836, 0.8455, 0.855, 0.8645, 0.855, 0.7505, 0.7505, 0.7505, 0.855, 0.8645, 0.855, 0.8455, 0.836]
    - [0.8265, 0.836, 0.855, 0.855, 0.855, 0.76, 0.76, 0.76, 0.855, 0.855, 0.855, 0.836, 0.8265]
    - [0.8075, 0.8265, 0.8455, 0.855, 0.855, 0.7695, 0.7695, 0.7695, 0.855, 0.855, 0.8455, 0.8265, 0.8075]
    - [0.7885, 0.8075, 0.8265, 0.8455, 0.8455, 0.779, 0.779, 0.779, 0.8455, 0.8455, 0.8265, 0.8075, 0.7885]
    - [0.76, 0.7885, 0.8075, 0.8265, 0.8455, 0.779, 0.779, 0.779, 0.8455, 0.8265, 0.8075, 0.7885, 0.76]
    - [0.722, 0.7505, 0.779, 0.8075, 0.8265, 0.779, 0.779, 0.779, 0.8265, 0.8075, 0.779, 0.7505, 0.722]
    - [0.646, 0.684, 0.722, 0.76, 0.798, 0.7695, 0.76, 0.7695, 0.798, 0.76, 0.722, 0.684, 0.646]
    - [0.494, 0.5415, 0.5985, 0.6555, 0.7315, 0.76, 0.76, 0.76, 0.7315, 0.6555, 0.5985, 0.5415, 0.494]
    - [0.494, 0.5415, 0.5985, 0.6555, 0.7315, 0.76, 0.76, 0.76, 0.7315, 0.6555, 0.5985, 0.5415, 0.494]
    - [0.494, 0.5415, 0.5985, 0.6555, 0.7315, 0.76, 0.76, 0.76, 0.7315, 0.6555, 0.5985, 0.5415, 0.494]
    - [0.646, 0.684, 0.722, 0.76, 0.798, 0.7695, 0.76, 0.7695, 0.798, 0.76, 0.722, 0.684, 0.646]
    - [0.722, 0.7505, 0.779, 0.8075, 0.8265, 0.779, 0.779, 0.779, 0.8265, 0.8075, 0.779, 0.7505, 0.722]
    - [0.76, 0.7885, 0.8075, 0.8265, 0.8455, 0.779, 0.779, 0.779, 0.8455, 0.8265, 0.8075, 0.7885, 0.76]
    - [0.7885, 0.8075, 0.8265, 0.8455, 0.8455, 0.779, 0.779, 0.779, 0.8455, 0.8455, 0.8265, 0.8075, 0.7885]
    - [0.8075, 0.8265, 0.8455, 0.855, 0.855, 0.7695, 0.7695, 0.7695, 0.855, 0.855, 0.8455, 0.8265, 0.8075]
    - [0.8265, 0.836, 0.855, 0.855, 0.855, 0.76, 0.76, 0.76, 0.855, 0.855, 0.855, 0.836, 0.8265]
    - [0.836, 0.8455, 0.855, 0.8645, 0.855, 0.7505, 0.7505, 0.7505, 0.855, 0.8645, 0.855, 0.8455, 0.836]
    - [0.836, 0.8455, 0.855, 0.8645, 0.855, 0.7505, 0.7505, 0.7505, 0.855, 0.8645, 0.855, 0.8455, 0.836]
    placeholder_speeds_rpm: [-5500.0, 0.0, 5500.0]
    placeholder_torques_nm: [0.0]
  envelope:
    speeds_rpm: [0.0, 500.0, 1000.0, 1500.0, 2000.0, 2500.0, 3000.0, 3500.0, 4000.0, 5500.0]
    torques_nm: [55.0, 55.0, 55.0, 55.0, 55.0, 55.0, 48.0, 41.0, 36.0, 26.0]
  torque_factor: 2.0
  speed_factor: 1.0
  max_speed_rpm: 5500.0
  mass_kg: 25.0
sources:
- 'Efficiency map and torque envelope: NREL ADVISOR 2003 (GitHub huckl3b3rry87/ADVISOR_555 @ 9ce6aab2, ADVISOR licence, *_proprietary=0) data/generator/GC_PRIUS_JPN.m (1998 Japanese Prius MG1, 15 kW; UQM
  testing), via ../shared/data/mg1_efficiency_GC_PRIUS_JPN_long.csv (column eff_machine_plus_inverter, inverter included) and mg1_max_torque_GC_PRIUS_JPN.csv (the source calls the envelope ''a guess'').'
- The source's torque is input torque (> 0 generating at positive speed); torques here are negated to the ashev convention (torque delivered to the shaft).
- Measured only 5-55 N m at 500-4000 rpm; the 0 and 5500 rpm rows and the 0 N m column are copies of neighbours and are excluded from the fit (negative speeds and torques are the source's mirror image).
- 'Scaled to the thesis''s 30 kW MG1 (Table 3.1; no open 2004 MG1 rating was found): torque x 2, speed range kept, so the ~15 kW envelope becomes ~30 kW; efficiency unchanged at corresponding points.'
- 'Mass 25.00 kg: thesis Table 3.1.'
