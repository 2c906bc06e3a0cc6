# Experiment Two, canonical scenario one: closing and re-opening gap.
name: closing_reopening
description: >
  A 2.0 m wide corridor; two agents halfway along it move towards each other across the
  corridor and back (0.3 m/s, back and forth). When they are apart the central gap between them is open
  (1.0 m) and the gaps to the walls are closed; when they meet the central gap closes. The
  robot must drive from the left end to the right end through the central gap, waiting for
  it to re-open (DGap+ propagates the gap through its closing and re-opening; DGap cannot).
time_limit: 60.0
world:
  boundary: [[0, -1.0], [14, -1.0], [14, 1.0], [0, 1.0]]
robot: {radius: 0.2, max_linear_velocity: 1.0, max_angular_velocity: 1.0}
starts: [[0.7, 0.0, 0.0]]
goals: [[13.0, 0.0]]
agent_defaults: {type: waypoint, radius: 0.25, speed: 0.3, speed_noise: 0.0, loop: false}
agents:
  - {path: [[6.0, 0.74], [6.0, 0.28]]}      # upper agent: wall side <-> centre
  - {path: [[6.0, -0.74], [6.0, -0.28]]}    # lower agent, mirrored, in phase
