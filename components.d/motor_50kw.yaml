name: motor_50kw
type: electric_machine
description: 2004 Prius MG2 class traction motor, 50 kW peak
parameters:
  max_power_kw: 50.0
  max_torque_nm: 400.0
  max_speed_rad_s: 628.3
  efficiency: 0.9
  mass_kg: 86.76
sources:
  - "50 kW, 400 N m, 6000 rpm (628.3 rad/s): ORNL/TM-2010/253 via ../shared/data/prius2004_ratings.yaml"
  - "Mass 86.76 kg: thesis Table 3.1"
notes: "Constant efficiency 0.9 is an analytic stand-in for the fitted map."
