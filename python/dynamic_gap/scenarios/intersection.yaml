# Experiment Two, canonical scenario four: four-way intersection with two crossing agents.
name: intersection
description: >
  Two 2.4 m wide corridors crossing at the origin, arms 7 m long. The robot drives from the
  left arm to the right arm; two agents walk the vertical corridor in opposite directions
  (0.7 m/s, 0.5 m apart sideways) through the intersection and back, so the gap between
  them closes in the centre and re-opens as they separate.
time_limit: 60.0
world:
  boundary: [[-7, -1.2], [-1.2, -1.2], [-1.2, -7], [1.2, -7], [1.2, -1.2], [7, -1.2],
             [7, 1.2], [1.2, 1.2], [1.2, 7], [-1.2, 7], [-1.2, 1.2], [-7, 1.2]]
robot: {radius: 0.2, max_linear_velocity: 1.0, max_angular_velocity: 1.0}
starts: [[-6.3, 0.0, 0.0]]
goals: [[6.3, 0.0]]
agent_defaults: {type: waypoint, radius: 0.25, speed: 0.7, speed_noise: 0.0, loop: false}
agents:
  - {path: [[-0.25, 6.2], [-0.25, -6.2]]}   # top to bottom
  - {path: [[0.25, -6.2], [0.25, 6.2]]}     # bottom to top
