name: engine_57kw
type: engine
description: 2004 Prius 1.5 L 1NZ-FXE class engine, 57 kW
parameters:
  max_power_kw: 57.0
  max_torque_nm: 111.0
  max_speed_rad_s: 523.6
  bsfc_g_per_kwh: 240.0
  lhv_kj_per_g: 42.6
  mass_kg: 34.0
sources:
  - "Power 57 kW @ 5000 rpm (523.6 rad/s): ORNL/TM-2006/423 abstract, via ../shared/data/prius2004_ratings.yaml"
  - "Torque 111 N m: Edmunds 2004 Prius specs, via prius2004_ratings.yaml"
  - "Mass 34.00 kg: thesis Table 3.1"
  - "LHV 42.6 kJ/g: ADVISOR FC_PRIUS_JPN (SOURCES.md)"
notes: "Constant BSFC of 240 g/kWh is an analytic stand-in near the ADVISOR map's 226 g/kWh minimum."
