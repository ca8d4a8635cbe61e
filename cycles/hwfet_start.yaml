name: hwfet_start
description: The first 120 s of HWFET (its launch to 77 km/h), a short cycle for smoke runs of the screening.
sources: ["Window of the EPA HWFET schedule (cycles/hwfet.csv)"]
segments:
  - cycle: hwfet
    start_s: 0
    end_s: 120
