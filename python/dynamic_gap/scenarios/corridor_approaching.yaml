# Experiment Two, canonical scenario three: approaching corridor wide enough to pass.
name: corridor_approaching
description: >
  A 2.0 m wide, 14 m long corridor; an agent walks down its centre towards the robot at
  0.8 m/s. The corridor leaves room (0.75 m each side) to pass the agent on either side.
time_limit: 60.0
world:
  boundary: [[0, -1.0], [14, -1.0], [14, 1.0], [0, 1.0]]
robot: {radius: 0.2, max_linear_velocity: 1.0, max_angular_velocity: 1.0}
starts: [[0.7, 0.0, 0.0]]
goals: [[13.2, 0.0]]
agents:
  - {type: waypoint, path: [[13.0, 0.05], [0.6, 0.05]], speed: 0.8, radius: 0.25, speed_noise: 0.0, loop: false}
