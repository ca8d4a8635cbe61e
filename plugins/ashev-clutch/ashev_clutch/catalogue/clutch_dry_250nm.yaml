name: clutch_dry_250nm
type: clutch
description: Single-plate dry clutch between the engine and the gearbox of a parallel hybrid
parameters:
  max_torque_nm: 250.0
  mass_kg: 6.0
sources:
  - >-
    Project estimate, not measured data: a clutch is sized for about twice the engine's peak
    torque (engine_57kw: about 123 N*m after its ADVISOR scaling), rounded up to 250 N*m.
  - >-
    Mass: a project estimate of 6 kg for a single-plate dry clutch of this capacity (pressure
    plate and disc; the flywheel counts as the engine's). Both numbers scale linearly with the
    instance's scale factor.
