name: quick
description: >-
  A smoke run of the screening machinery: six genomes of the thesis's space (the Prius-like
  powersplit, the series, the parallel and three more), two short stages on coarse grids.
space: thesis
genomes:
  - '101010000010000100000101000000000000111'
  - '101000000010100000000000000000000000111'
  - '101000010010000001000000000000000000101'
  - '110100000000000000000000000000000000011'
  - '110000010000100001000000000000000000011'
  - '101000100010010000000101000000000000111'
references:
  prius: powersplit
stages:
  - name: launch
    cycle: hwfet_start
    vars: [ice, em]
    bounds: [0.5, 2.0]
    tolerance: 0.25
    max_iterations: 3
    grid: {bat.soc: 101}
    controls: {ice.shaft.torque: 9, ice.shaft.speed: 9}
    terminal_tolerance: 0.005
    keep: feasible
  - name: best
    cycle: hwfet_start
    vars: []
    grid: {bat.soc: 101}
    controls: {ice.shaft.torque: 9, ice.shaft.speed: 9}
    terminal_tolerance: 0.005
    keep: best
    best: 3
