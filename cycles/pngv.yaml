# A hand-built performance cycle from the PNGV goals, as the reference thesis describes it
# (section 7.1, Fig. 7.2, middle). Format: docs/cycles.md. Points are [time_s, speed_kmh] with
# time relative to the segment's start; grade is rise over run.
name: pngv
description: >
  The PNGV performance goals as a 105 s cycle (105 steps of 1 s, 2.50 km). From rest to
  96 km/h (60 mph) in 14 s at constant acceleration (the goal is 13.5 s, rounded to 14 s as the
  thesis does); ease off to 88 km/h (55 mph) in 5 s; hold 88 km/h for 30 s on a 6.5 % grade;
  back on the level, accelerate from 88 to 112 km/h (55 to 70 mph) in 8 s; go on to the
  130 km/h top speed in 12 s and hold it for 10 s; brake to rest in 26 s (1.39 m/s2).
  The grade is 6.5 % (0.065), the PNGV gradeability goal (55 mph on a 6.5 % grade, sustained
  for 20 minutes); the thesis's "6.5 degree" (11.4 %) is taken as a slip. The hold is short, not
  20 minutes, because the thesis's fuel on its PNGV cycle (107 to 112 g for the best
  topologies, against about 614 g on PNGV + HWFET, so about a fifth of HWFET's) points to a
  cycle of one to two minutes. For the thesis vehicle (1400 kg, Table 5.2) HWFET needs 6.6 MJ of
  positive traction energy and this cycle 2.5 MJ; a 60 s hold would make it 3.5 MJ and a
  20-minute hold some 40 MJ. 30 s is a real hold (about 0.7 km uphill at 31 kW at the road)
  that keeps the cycle near the size the thesis's figures imply. The transitions (ease-off,
  climb to top speed, braking) are this project's choice; the thesis gives none.
sources:
  - "PNGV goals as listed in the reference thesis, section 7.1: 0-96 km/h in 13.5 s (rounded to 14 s), 88 km/h on a grade, 88-112 km/h in 8 s, 130 km/h top speed"
  - "Grade 6.5 % rather than 6.5 degrees: the PNGV gradeability goal, 55 mph on a 6.5 % grade for 20 minutes"
  - "Hold length and transitions: project choice, sized against the thesis's PNGV and PNGV + HWFET fuel figures (Tables 7.2 and 7.3)"
segments:
  - note: launch, 0 to 96 km/h in 14 s
    points: [[0, 0], [14, 96]]
  - note: ease off to the grade speed
    points: [[0, 96], [5, 88]]
  - note: gradeability, 88 km/h on a 6.5 % grade for 30 s
    grade: 0.065
    points: [[0, 88], [30, 88]]
  - note: passing, 88 to 112 km/h in 8 s on the level
    points: [[0, 88], [8, 112]]
  - note: top speed, 130 km/h held for 10 s
    points: [[0, 112], [12, 130], [22, 130]]
  - note: brake to rest
    points: [[0, 130], [26, 0]]
