name: supercap_maxwell_144v
type: supercapacitor
description: Three Maxwell BMOD0165 P048 48 V modules in series (55 F, 144 V, 159 Wh stored at rated voltage)
parameters:
  capacitance_f: 55.0
  series_resistance_ohm: 0.0189
  min_voltage_v: 72.0
  max_voltage_v: 144.0
  initial_voltage_v: 114.0
  max_cell_current_a: 1900.0
  max_bus_current_a: 100.0
  converter_efficiency: 0.95
  control_points: 9
  mass_kg: 40.5
sources:
  - >-
    Module figures: Maxwell Technologies datasheet "48V Modules", document 1009365.13,
    BMOD0165 P048 B01/BXX: rated capacitance 165 F, maximum initial ESR (DC) 6.3 mOhm, rated
    voltage 48 V, absolute maximum current 1,900 A, stored energy 53 Wh, typical mass 13.5 kg.
  - >-
    Pack: three modules in series, so 165/3 = 55 F, 3 x 6.3 = 18.9 mOhm, 144 V, 40.5 kg; the
    current limit stays 1,900 A. Scaling the instance puts strings in parallel.
  - >-
    Project choices, not data: the window 72-144 V (half the rated voltage at the bottom, three
    quarters of the energy usable); initial and final voltage 114 V (half the usable energy);
    a DC/DC converter of efficiency 0.95 (the battery inverter's value, thesis eq. 3.14) limited
    to 100 A at the bus (20 kW on the 201.6 V bus of the shipped battery).
