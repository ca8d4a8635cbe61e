name: battery_prius2010_6_5ah
type: battery
description: 2010 Prius NiMH pack (28 prismatic modules, 201.6 V nominal, 6.5 Ah), whole-pack OCV and resistance
parameters:
  soc: [0.0, 0.018519, 0.037037, 0.055556, 0.074074, 0.092593, 0.111111, 0.12963, 0.148148, 0.166667, 0.185185, 0.203704, 0.222222, 0.240741, 0.259259, 0.277778, 0.296296, 0.314815, 0.333333, 0.351852,
    0.37037, 0.388889, 0.407407, 0.425926, 0.444444, 0.462963, 0.481481, 0.5, 0.518519, 0.537037, 0.555556, 0.574074, 0.592593, 0.611111, 0.62963, 0.648148, 0.666667, 0.685185, 0.703704, 0.722222, 0.740741,
    0.759259, 0.777778, 0.796296, 0.814815, 0.833333, 0.851852, 0.87037, 0.888889, 0.907407, 0.925926, 0.944444, 0.962963, 0.981481, 1.0]
  module_ocv_v: [170.0, 187.0, 195.0, 199.25, 201.64, 203.4, 204.28, 205.51, 206.47, 207.46, 208.41, 209.19, 209.91, 210.66, 211.29, 211.82, 212.39, 212.9, 213.35, 213.77, 214.15, 214.47, 214.77, 215.03,
    215.29, 215.53, 215.75, 215.94, 216.12, 216.27, 216.42, 216.57, 216.71, 216.86, 217.0, 217.16, 217.29, 217.39, 217.56, 217.76, 217.96, 218.26, 218.66, 219.02, 219.36, 219.86, 220.46, 221.08, 221.82,
    222.82, 224.02, 225.42, 227.1, 229.0, 233.02]
  module_discharge_resistance_ohm: [0.43, 0.428, 0.427, 0.425, 0.423, 0.422, 0.42, 0.418, 0.417, 0.415, 0.413, 0.412, 0.41, 0.411, 0.412, 0.413, 0.413, 0.414, 0.415, 0.416, 0.417, 0.418, 0.418, 0.419, 0.42,
    0.421, 0.422, 0.423, 0.424, 0.425, 0.426, 0.427, 0.428, 0.431, 0.435, 0.438, 0.442, 0.445, 0.448, 0.452, 0.455, 0.461, 0.466, 0.472, 0.478, 0.483, 0.489, 0.494, 0.5, 0.515, 0.529, 0.544, 0.558, 0.573,
    0.587]
  module_charge_resistance_ohm: [0.47, 0.465, 0.46, 0.455, 0.45, 0.445, 0.44, 0.438, 0.437, 0.435, 0.433, 0.432, 0.43, 0.43, 0.43, 0.43, 0.43, 0.43, 0.431, 0.433, 0.434, 0.436, 0.437, 0.439, 0.44, 0.442,
    0.443, 0.445, 0.446, 0.448, 0.449, 0.451, 0.452, 0.455, 0.458, 0.461, 0.464, 0.467, 0.473, 0.48, 0.486, 0.492, 0.499, 0.505, 0.513, 0.521, 0.53, 0.538, 0.546, 0.559, 0.578, 0.596, 0.614, 0.632, 0.65]
  modules_in_series: 1
  capacity_ah: 6.5
  nominal_voltage_v: 201.6
  module_min_voltage_v: 168.0
  module_max_voltage_v: 252.0
  coulombic_efficiency: 0.905
  inverter_efficiency: 0.95
  mass_kg: 35.7
sources:
- 'Whole-pack OCV and charge/discharge resistance vs SOC (the ''module'' fields hold the pack, modules_in_series 1): GitHub huckl3b3rry87/Powertrain-Design2 @ 0ef9584f, Components/Battery_int.m (''Battery
  Parameters, Chiao-Ting 10/10/2013''), citing T. Gray and M. Shirk, INL/EXT-13-28025 (2013), via ../shared/data/battery_ocv_rint_ALT_2010Prius_pack_PowertrainDesign2.csv. Caveats: no licence file in that
  repository, values not checked against the INL report, and a comment there says the resistance may have been scaled down by its author.'
- 'Capacity 6.5 Ah and 201.6 V nominal (168 cells): the source file and prius2004_ratings.yaml.'
- Voltage limits 168-252 V = 1.0-1.5 V per cell, the per-cell limits of ADVISOR ESS_NIMH6 (6-9 V per six-cell module); coulombic efficiency 0.905 from ESS_NIMH6 (the source gives none).
- 'Inverter efficiency 0.95: thesis eq. 3.14. Mass 35.70 kg: thesis Table 3.1.'
- 'Why it is the baseline of the shipped topologies: its discharge limit at the voltage limit is about 18 kW, the class of the Prius pack (~20 kW); the Insight-module pack of battery_nimh_6_5ah gives only
  about 10 kW, too little for the UDDS launches of any of the baseline topologies.'
