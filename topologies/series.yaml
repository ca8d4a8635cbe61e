name: series
description: >-
  Series hybrid (thesis Fig. 4.1): the engine drives the generator only; the traction motor
  alone drives the final drive; both machines and the battery share the bus.
instances:
  fd: {component: final_drive_3_93}
  brake: {component: friction_brake}
  ice: {component: engine_57kw}
  em: {component: motor_50kw}
  gen: {component: generator_30kw}
  bat: {component: battery_prius2010_6_5ah}
nodes:
  rotational:
    - [fd.shaft, brake.disc, em.shaft]
    - [ice.shaft, gen.shaft]
  electrical:
    - {name: bus, ports: [em.terminal, gen.terminal, bat.terminal]}
