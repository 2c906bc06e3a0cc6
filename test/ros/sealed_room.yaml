# Scenario of test/ros/move_base_sealed.test: a wall from boundary to boundary between the
# robot and its goal, so no path exists: move_base's global planner fails, its recovery
# behaviours run (clear, rotate, clear, rotate) and it aborts; the robot must touch nothing.
name: sealed_room
description: >
  A 12 x 8 m room split by a wall at x = 0; the robot starts at x = -3, the goal is at x = 3.
time_limit: 120.0
world:
  boundary: [[-6, -4], [6, -4], [6, 4], [-6, 4]]
  walls:
    - [0, -4, 0, 4]
robot: {radius: 0.2, max_linear_velocity: 1.0, max_angular_velocity: 1.0}
starts: [[-3.0, 0.0, 0.0]]
goals: [[3.0, 0.0]]
agents: []
