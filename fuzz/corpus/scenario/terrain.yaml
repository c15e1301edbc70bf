name: terrain
robot: ../robots/stick_insect.yaml
world:
  leg_compliance: 0.03
  blocks: [{x: [2.0, 3.0], height: 0.1}, {x: [4, 4.2], y: [-1, 1], height: 0.2}]
  steps: [{x: 0.7, z: 0.10}, {x: 1.7, z: -0.05}, {x: 5, z: 0}]
  tiles: [{x: [6, 8], y: [-1, 1], size: 0.1, height: [0, 0.05], seed: 3}]
