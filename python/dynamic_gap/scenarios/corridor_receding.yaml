# Experiment Two, canonical scenario two: receding corridor (trail the agent through the ungap).
name: corridor_receding
description: >
  A 0.8 m wide, 10 m long corridor, too narrow for the robot (0.4 m) to pass the agent
  (0.5 m) walking away from it at 0.5 m/s. The gaps beside the agent lead into the walls;
  the way through is the ungap the agent occupies now and vacates ahead of the robot. The
  corridor opens into a 6 x 6 m room where the agent turns away and stops; the goal is in
  that room.
time_limit: 60.0
world:
  boundary: [[0, -0.4], [10, -0.4], [10, -3.0], [16, -3.0], [16, 3.0], [10, 3.0], [10, 0.4], [0, 0.4]]
robot: {radius: 0.2, max_linear_velocity: 1.0, max_angular_velocity: 1.0}
starts: [[0.6, 0.0, 0.0]]
goals: [[13.5, -1.0]]
agents:
  - {type: waypoint, path: [[2.2, 0.0], [10.8, 0.0], [15.0, 2.3]], speed: 0.5, radius: 0.25, speed_noise: 0.0, loop: false}
