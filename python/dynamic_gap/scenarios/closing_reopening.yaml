# Experiment Two, canonical scenario one: closing and re-opening gap.
name: closing_reopening
description: >
  A 4 m wide corridor with a 3 m doorway (door-frame stubs from the walls) halfway along it.
  Two agents walk across the doorway towards each other, meet in its middle (the gap between
  them closes: no free space for about 1.5 s) and walk back to the door frames (the gap
  re-opens to 2.0 m; the gaps beside them, to the frames, stay closed), back and forth at
  0.4 m/s (a 5 s period; wider than the robot's inflated 0.6 m for about 3.5 s of it). The
  phase makes the gap close as the robot arrives: it must either pass before the closing
  or wait for the re-opening, which DGap+ predicts by propagating the gap through both.
time_limit: 60.0
world:
  boundary: [[0, -2.0], [14, -2.0], [14, 2.0], [0, 2.0]]
  walls:
    - [6.0, 2.0, 6.0, 1.5]      # upper door frame
    - [6.0, -2.0, 6.0, -1.5]    # lower door frame
robot: {radius: 0.2, max_linear_velocity: 1.0, max_angular_velocity: 1.0}
starts: [[0.7, 0.0, 0.0]]
goals: [[13.0, 0.0]]
agent_defaults: {type: waypoint, radius: 0.25, speed: 0.4, speed_noise: 0.0, loop: false, offset: 0.9}
agents:
  - {path: [[6.0, 1.24], [6.0, 0.25]]}      # upper agent: door frame <-> middle
  - {path: [[6.0, -1.24], [6.0, -0.25]]}    # lower agent, mirrored, in phase
