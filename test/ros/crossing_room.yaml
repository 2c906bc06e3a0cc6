# Scenario of the end-to-end rostest (test/ros/sim_crossing.test): two people cross the robot's
# straight path in an open room, each timed to meet the robot. The robot (0.2 m, 1 m/s, as the
# canonical scenarios) drives from x = -5 to x = 5 and is at x = 0 after about 5.5 s, when the
# first person, walking up from y = -3.5 at 0.5 m/s, is 0.75 m below the path; the second walks
# down at x = 2.5 and crosses y = 0 at 7 s, as the robot arrives there. Both walk on, back and forth.
name: crossing_room
description: >
  A 12 x 8 m room; two agents cross the robot's path in opposite directions at 0.5 m/s,
  timed so that the robot meets each of them near its path.
time_limit: 60.0
world:
  boundary: [[-6, -4], [6, -4], [6, 4], [-6, 4]]
robot: {radius: 0.2, max_linear_velocity: 1.0, max_angular_velocity: 1.0}
starts: [[-5.0, 0.0, 0.0]]
goals: [[5.0, 0.0]]
agent_defaults: {type: waypoint, radius: 0.25, speed: 0.5, speed_noise: 0.0, loop: false}
agents:
  - {path: [[0.0, -3.5], [0.0, 3.5]]}     # up through the room's centre
  - {path: [[2.5, 3.5], [2.5, -3.5]]}     # down, 2.5 m further on
