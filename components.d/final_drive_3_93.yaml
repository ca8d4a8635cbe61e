name: final_drive_3_93
type: final_drive
description: Thesis baseline vehicle (Table 5.2) with its 3.93 final drive
parameters:
  ratio: 3.93
  efficiency: 0.97
  glider_mass_kg: 1178.54
  frontal_area_m2: 1.746
  drag_coefficient: 0.3
  rolling_coefficient: 0.015
  wheel_radius_m: 0.287
  air_density_kg_m3: 1.2
  rotational_inertia_factor: 0.05
sources:
  - "Ratio, wheel radius, frontal area, drag and rolling coefficients: thesis Table 5.2"
  - "Efficiency 0.97: thesis eq. 3.6 (3 % loss)"
  - "Glider mass: 1400 kg (thesis Table 5.2, with the powersplit's components) minus the Table 3.1 masses of engine, motor, generator, planetary and battery (221.46 kg) = 1178.54 kg"
  - "Air density 1.2 kg/m3: project choice (1 atm, about 20 C); Table 5.2 gives none"
  - "Rotational inertia factor lambda = 0.05 (eq. 3.5): project choice. The thesis gives no value; textbook rotating-mass factors of cars lie between a few percent and about 10 % of the vehicle mass, and a single-ratio hybrid (wheels, final drive, rotors) sits low in that range"
