# The part of US06 the reference thesis used to screen topologies (its section 7.1, Fig. 7.2,
# top, shaded area). Format: docs/cycles.md.
name: us06_segment
description: >
  US06 from 45 s to 130 s (85 steps of 1 s): the second trip of the schedule, from rest to
  rest. The vehicle stands still from 41 s to 48 s, pulls away at 49 s, reaches 90.8 km/h at
  67 s, eases to about 83 km/h, accelerates again to the trip's peak of 113.8 km/h at 96 s and
  brakes back to rest by 128 s (still at rest at 130 s). It is the only trip of US06 that climbs
  from rest to about 110 km/h and returns to rest within a short window: the trip before it
  peaks at 71 km/h, the one after it (135 s to 493 s) is the six-minute high-speed stretch, and
  the last two peak at 48 and 83 km/h. This matches the thesis's description of the screened
  part: short, "slowly accelerates to 110 km/h", and "the most difficult acceleration profile"
  of a window that starts and ends at rest. The window is chosen from the data; the thesis
  gives no exact bounds.
sources:
  - "US EPA US06 driving schedule (cycles/us06.csv)"
  - "Screening window: reference thesis (Automated Topology Synthesis and Optimization of Hybrid Electric Vehicle Powertrains), section 7.1 and Fig. 7.2, top (shaded area); bounds chosen from the data"
segments:
  - cycle: us06
    start_s: 45
    end_s: 130
