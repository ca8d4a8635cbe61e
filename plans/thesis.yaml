name: thesis
description: >-
  The thesis's screening (section 7.1, Table 7.1): every genome of the thesis's space; sized on
  the hardest US06 acceleration (ICE, EM, GEN), then on the PNGV goals (all five factors), the
  best 20 then on PNGV + HWFET with wider bounds, with the Prius-like powersplit and the series
  always included. Stages 1-3 use coarser DP grids than stage 4 (stated per stage). Polling is
  opportunistic, as in MATLAB's patternsearch; stage 4 starts from the stage-2 sizes with a
  step of 0.25 rather than 0.5, since it refines them.
space: thesis
references:
  prius: powersplit
  series: series
stages:
  - name: us06
    cycle: us06_segment
    vars: [ice, em, gen]
    bounds: [0.5, 2.0]
    tolerance: 0.1
    max_iterations: 100
    grid: {bat.soc: 201}
    controls: {ice.shaft.torque: 11, ice.shaft.speed: 11}
    keep: feasible
  - name: pngv
    cycle: pngv
    vars: [ice, em, gen, gb, bat]
    bounds: [0.5, 2.0]
    grid: {bat.soc: 401}
    controls: {ice.shaft.torque: 16, ice.shaft.speed: 16}
    keep: feasible
  - name: pngv_best20
    cycle: pngv
    vars: []
    grid: {bat.soc: 401}
    controls: {ice.shaft.torque: 16, ice.shaft.speed: 16}
    keep: best
    best: 20
  - name: pngv_hwfet
    cycle: pngv_hwfet
    vars: [ice, em, gen, gb, bat]
    bounds: [0.25, 2.0]
    initial_step: 0.25
    grid: {bat.soc: 1001}
    # >= 500 control combinations for every class, counted as the thesis counts them (section
    # 6.2: engine torque x brake x engine speed): 34 x 5 gears x 3 brake fractions = 510 for a
    # parallel hybrid, 34 x 7 x 3 = 714 where the engine speed is free, 34 x 7 x 5 x 3 = 3570
    # with a gearbox as well.
    controls: {ice.shaft.torque: 34, ice.shaft.speed: 7}
    keep: all
