# PNGV performance cycle followed by HWFET, as in the reference thesis (section 7.1, Fig. 7.2,
# bottom). Format: docs/cycles.md.
name: pngv_hwfet
description: >
  The PNGV performance cycle (pngv) followed by the US EPA Highway Fuel Economy Test (hwfet):
  performance goals plus average highway driving, for the thesis's final sizing stage. PNGV
  ends at rest and HWFET starts at rest, so the two join at a standstill.
sources:
  - "Reference thesis, section 7.1 and Fig. 7.2, bottom"
segments:
  - cycle: pngv
  - cycle: hwfet
