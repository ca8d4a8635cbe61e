name: battery_nimh_6_5ah
type: battery
description: 2004 Prius class NiMH pack, 168 cells, 6.5 Ah
parameters:
  capacity_ah: 6.5
  nominal_voltage_v: 201.6
  max_discharge_power_kw: 21.0
  max_charge_power_kw: 21.0
  mass_kg: 35.7
sources:
  - "201.6 V (168 cells x 1.2 V) and 6.5 Ah: ORNL/TM-2010/253 via ../shared/data/prius2004_ratings.yaml"
  - "Mass 35.70 kg: thesis Table 3.1"
notes: "Power limits of 21 kW are an unverified headline figure (prius2004_ratings.yaml)."
