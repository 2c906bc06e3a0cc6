# Experiment Three: the Hospital environment (34 x 24 m, small rooms, tight passages, corridors).
name: hospital
description: >
  A 34 x 24 m floor: a 3 m wide corridor (y = 10..13) along its length, five rooms above it
  and four below, each joined to the corridor by a 1.2 m door; 0.9 m passages join some
  neighbouring rooms; beds (2.0 x 1.0 m) in the upper rooms and a wall splitting one lower
  room. Starts in the lower rooms and at the corridor's west end, goals in the upper rooms
  (25 trials, 15-40 m of path through doors and the corridor). Fifteen open-loop agents: five
  walk the corridor end to end, ten walk between rooms through the doors (A* paths).
time_limit: 180.0
world:
  boundary: [[0, 0], [34, 0], [34, 24], [0, 24]]
  walls:
    # corridor's upper wall, doors (1.2 m) at x = 3.5, 10.5, 17, 23.5, 30.5
    - [0, 13, 2.9, 13]
    - [4.1, 13, 9.9, 13]
    - [11.1, 13, 16.4, 13]
    - [17.6, 13, 22.9, 13]
    - [24.1, 13, 29.9, 13]
    - [31.1, 13, 34, 13]
    # corridor's lower wall, doors at x = 4.25, 12.75, 21.25, 29.75
    - [0, 10, 3.65, 10]
    - [4.85, 10, 12.15, 10]
    - [13.35, 10, 20.65, 10]
    - [21.85, 10, 29.15, 10]
    - [30.35, 10, 34, 10]
    # upper room partitions; 0.9 m passages at y = 21..21.9 through x = 7 and x = 20
    - [7, 13, 7, 21]
    - [7, 21.9, 7, 24]
    - [14, 13, 14, 24]
    - [20, 13, 20, 21]
    - [20, 21.9, 20, 24]
    - [27, 13, 27, 24]
    # lower room partitions; 0.9 m passage at y = 2..2.9 through x = 17
    - [8.5, 0, 8.5, 10]
    - [17, 0, 17, 2]
    - [17, 2.9, 17, 10]
    - [25.5, 0, 25.5, 10]
    # wall splitting the room x = 25.5..34 into two small rooms, 1.0 m door at x = 31.5
    - [25.5, 5, 31, 5]
    - [32, 5, 34, 5]
  obstacles:
    # beds against the upper rooms' back wall
    - [[1.0, 22.5], [3.0, 22.5], [3.0, 23.5], [1.0, 23.5]]
    - [[9.5, 22.5], [11.5, 22.5], [11.5, 23.5], [9.5, 23.5]]
    - [[15.5, 22.5], [17.5, 22.5], [17.5, 23.5], [15.5, 23.5]]
    - [[22.5, 22.5], [24.5, 22.5], [24.5, 23.5], [22.5, 23.5]]
    - [[29.5, 22.5], [31.5, 22.5], [31.5, 23.5], [29.5, 23.5]]
    # a cabinet in the lower west room
    - [[1.0, 1.0], [2.0, 1.0], [2.0, 3.0], [1.0, 3.0]]
robot: {radius: 0.2, max_linear_velocity: 1.0, max_angular_velocity: 1.0}
starts: [[4.25, 5.0, 1.5708], [12.75, 5.0, 1.5708], [21.25, 4.0, 1.5708], [29.75, 2.5, 1.5708], [1.5, 11.5, 0.0]]
goals: [[3.5, 18.5], [10.5, 18.5], [17.0, 18.0], [23.5, 18.5], [30.5, 18.5]]
# Agents: radius 0.25 m, nominal speed 0.5-0.9 m/s, speed noise 0.1 (WaypointAgent), paths by A*.
agent_defaults: {type: waypoint, radius: 0.25, speed_noise: 0.1, loop: false}
agents:
  - {path: [[1.0, 11.0], [33.0, 11.0]], speed: 0.8}
  - {path: [[33.0, 12.0], [1.0, 12.0]], speed: 0.7}
  - {path: [[8.0, 11.6], [33.0, 11.6]], speed: 0.6}
  - {path: [[26.0, 10.7], [1.0, 10.7]], speed: 0.9}
  - {path: [[16.0, 12.3], [33.0, 12.3], [1.0, 12.3]], speed: 0.5}
  - {start: [4.0, 7.0], goal: [10.0, 17.0], speed: 0.7}
  - {start: [12.0, 8.0], goal: [3.0, 16.0], speed: 0.6}
  - {start: [21.0, 7.0], goal: [17.5, 16.0], speed: 0.8}
  - {start: [29.0, 8.0], goal: [24.0, 16.0], speed: 0.5}
  - {start: [30.0, 16.0], goal: [13.0, 7.0], speed: 0.7}
  - {start: [5.0, 20.0], goal: [11.0, 20.5], speed: 0.6}
  - {start: [16.0, 20.0], goal: [23.0, 20.0], speed: 0.8}
  - {start: [14.0, 4.0], goal: [20.0, 3.5], speed: 0.5}
  - {start: [28.0, 3.0], goal: [30.0, 7.5], speed: 0.6}
  - {start: [24.0, 6.0], goal: [32.0, 17.0], speed: 0.9}
