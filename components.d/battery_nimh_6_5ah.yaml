name: battery_nimh_6_5ah
type: battery
description: NiMH pack of 28 six-cell modules (168 cells, 201.6 V nominal), 6.5 Ah
parameters:
  soc: [0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0]
  module_ocv_v: [7.237, 7.4047, 7.5106, 7.5873, 7.6459, 7.6909, 7.7294, 7.7666, 7.8078, 7.9143, 8.3645]
  module_discharge_resistance_ohm: [0.0377, 0.0338, 0.03, 0.028, 0.0275, 0.0268, 0.0269, 0.0273, 0.0283, 0.0298, 0.0312]
  module_charge_resistance_ohm: [0.0235, 0.022, 0.0205, 0.0198, 0.0198, 0.0196, 0.0198, 0.0197, 0.0203, 0.0204, 0.0204]
  modules_in_series: 28
  capacity_ah: 6.5
  nominal_voltage_v: 201.6
  module_min_voltage_v: 6.0
  module_max_voltage_v: 9.0
  coulombic_efficiency: 0.905
  inverter_efficiency: 0.95
  mass_kg: 35.7
sources:
- 'Module OCV and charge/discharge resistance vs SOC, voltage limits 6-9 V per module, coulombic efficiency 0.905: NREL ADVISOR 2003 (GitHub huckl3b3rry87/ADVISOR_555 @ 9ce6aab2, ADVISOR licence, *_proprietary=0)
  data/energy_storage/ESS_NIMH6.m (spiral-wound NiMH module, NREL HPPC test 2001, 25 C), via ../shared/data/battery_ocv_rint_ESS_NIMH6.csv.'
- 'Pack: 28 modules in series (the 2004 Prius layout: 168 cells, 201.6 V nominal, 6.5 Ah; ORNL/TM-2010/253 via prius2004_ratings.yaml). OCV and resistance scale with the module count. The thesis''s 271
  V bus does not match 168 cells x 1.2 V; 201.6 V is used as the nominal bus voltage.'
- 'Inverter efficiency 0.95: thesis eq. 3.14 (divides on discharge, multiplies on charge). The machines'' maps already include their own inverters, so this factor stands for the battery-side (boost) converter.'
- 'Mass 35.70 kg: thesis Table 3.1. Power limits are derived from OCV, resistance and the voltage limits.'
