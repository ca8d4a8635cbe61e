name: generator_30kw
type: electric_machine
description: Prius MG1 class generator, 30 kW peak (thesis Table 3.1)
parameters:
  max_power_kw: 30.0
  max_torque_nm: 160.0
  max_speed_rad_s: 1047.2
  efficiency: 0.9
  mass_kg: 25.0
sources:
  - "30 kW peak: thesis Table 3.1 (not confirmed by open sources, see prius2004_ratings.yaml)"
  - "Mass 25.00 kg: thesis Table 3.1"
notes: "Torque, speed and constant efficiency 0.9 are analytic stand-ins for the fitted map."
