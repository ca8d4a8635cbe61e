name: gearbox_5speed
type: gearbox
description: Autonomie default 5-speed manual gearbox
parameters:
  ratios: [3.32, 2.0, 1.36, 1.01, 0.82]
  mass_kg: 75.0
sources:
  - "Ratios: thesis eq. 3.12 and Table 3.1 (the default gearbox in Autonomie)"
  - "Mass: thesis Table 3.1 (75.00 kg; ratio scaling keeps the mass)"
