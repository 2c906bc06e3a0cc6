# Experiment Three: the Empty environment (one 31 x 24 m room).
name: empty
description: >
  One empty 31 x 24 m room. Five starts along the left wall, five goals along the right
  wall (25 trials, 23-27 m apart: ~25-35 s at 1 m/s). Fifteen open-loop agents walk
  back and forth between their start and goal: eight cross the room top to bottom, four
  walk against the robot's direction, three diagonally.
time_limit: 180.0
world:
  boundary: [[0, 0], [31, 0], [31, 24], [0, 24]]
robot: {radius: 0.2, max_linear_velocity: 1.0, max_angular_velocity: 1.0}
starts: [[2.5, 4.0, 0.0], [2.5, 8.0, 0.0], [2.5, 12.0, 0.0], [2.5, 16.0, 0.0], [2.5, 20.0, 0.0]]
goals: [[28.5, 4.0], [28.5, 8.0], [28.5, 12.0], [28.5, 16.0], [28.5, 20.0]]
# Agents: radius 0.25 m, nominal speed 0.5-0.9 m/s, speed noise 0.1 (WaypointAgent), so at most ~1.0 m/s.
agent_defaults: {type: waypoint, radius: 0.25, speed_noise: 0.1, loop: false}
agents:
  - {path: [[6.5, 2.0], [6.5, 22.0]], speed: 0.8}
  - {path: [[9.0, 22.0], [9.0, 2.0]], speed: 0.6}
  - {path: [[11.5, 2.0], [11.5, 22.0]], speed: 0.9}
  - {path: [[14.0, 22.0], [14.0, 2.0]], speed: 0.7}
  - {path: [[16.5, 2.0], [16.5, 22.0]], speed: 0.5}
  - {path: [[19.0, 22.0], [19.0, 2.0]], speed: 0.8}
  - {path: [[21.5, 2.0], [21.5, 22.0]], speed: 0.6}
  - {path: [[24.0, 22.0], [24.0, 2.0]], speed: 0.9}
  - {path: [[26.0, 6.0], [5.0, 6.0]], speed: 0.7}
  - {path: [[26.0, 10.0], [5.0, 10.0]], speed: 0.5}
  - {path: [[5.0, 14.0], [26.0, 14.0]], speed: 0.8}
  - {path: [[26.0, 18.0], [5.0, 18.0]], speed: 0.6}
  - {path: [[5.0, 2.0], [26.0, 22.0]], speed: 0.7}
  - {path: [[26.0, 2.0], [5.0, 22.0]], speed: 0.9}
  - {path: [[15.5, 3.0], [25.0, 12.0], [15.5, 21.0], [6.0, 12.0]], speed: 0.6, loop: true}   # closed diamond
