name: planetary_78_30
type: planetary_gear_set
description: Prius THS planetary gear set (powersplit device), 78 ring / 30 sun teeth
parameters:
  ring_teeth: 78
  sun_teeth: 30
  mass_kg: 40.0
sources:
  - "Teeth: thesis Table 3.1 ('Ring/Sun teeth ratio = 78/30'), ../shared/reference/ashev-thesis.txt"
  - "Mass: thesis Table 3.1 (40.00 kg, not scaled)"
