# Experiment Three: the Factory environment (38 x 19 m hall, isolated tables and pillars).
name: factory
description: >
  One 38 x 19 m hall with isolated static obstacles: twelve 0.6 x 0.6 m pillars on a grid
  and nine 2.0 x 1.0 m tables between them, leaving 2-3 m lanes. Starts along the left wall,
  goals along the right wall (25 trials, ~33-36 m). Fifteen open-loop agents walk between
  their start and goal and back along A* paths around the tables; most cross the hall
  lengthwise or diagonally, so several meet in the same open area.
time_limit: 180.0
world:
  boundary: [[0, 0], [38, 0], [38, 19], [0, 19]]
  obstacles:
    # pillars 0.6 x 0.6 m at x = 7, 13, 19, 25, 31, 35 and y = 4.5, 14.5
    - [[6.7, 4.2], [7.3, 4.2], [7.3, 4.8], [6.7, 4.8]]
    - [[12.7, 4.2], [13.3, 4.2], [13.3, 4.8], [12.7, 4.8]]
    - [[18.7, 4.2], [19.3, 4.2], [19.3, 4.8], [18.7, 4.8]]
    - [[24.7, 4.2], [25.3, 4.2], [25.3, 4.8], [24.7, 4.8]]
    - [[30.7, 4.2], [31.3, 4.2], [31.3, 4.8], [30.7, 4.8]]
    - [[34.7, 4.2], [35.3, 4.2], [35.3, 4.8], [34.7, 4.8]]
    - [[6.7, 14.2], [7.3, 14.2], [7.3, 14.8], [6.7, 14.8]]
    - [[12.7, 14.2], [13.3, 14.2], [13.3, 14.8], [12.7, 14.8]]
    - [[18.7, 14.2], [19.3, 14.2], [19.3, 14.8], [18.7, 14.8]]
    - [[24.7, 14.2], [25.3, 14.2], [25.3, 14.8], [24.7, 14.8]]
    - [[30.7, 14.2], [31.3, 14.2], [31.3, 14.8], [30.7, 14.8]]
    - [[34.7, 14.2], [35.3, 14.2], [35.3, 14.8], [34.7, 14.8]]
    # tables 2.0 x 1.0 m
    - [[9.0, 9.0], [11.0, 9.0], [11.0, 10.0], [9.0, 10.0]]
    - [[15.0, 7.0], [17.0, 7.0], [17.0, 8.0], [15.0, 8.0]]
    - [[15.0, 11.0], [17.0, 11.0], [17.0, 12.0], [15.0, 12.0]]
    - [[21.0, 9.0], [23.0, 9.0], [23.0, 10.0], [21.0, 10.0]]
    - [[27.0, 7.0], [29.0, 7.0], [29.0, 8.0], [27.0, 8.0]]
    - [[27.0, 11.0], [29.0, 11.0], [29.0, 12.0], [27.0, 12.0]]
    - [[32.5, 9.0], [34.0, 9.0], [34.0, 10.0], [32.5, 10.0]]
    - [[9.5, 1.5], [11.5, 1.5], [11.5, 2.5], [9.5, 2.5]]
    - [[21.5, 16.5], [23.5, 16.5], [23.5, 17.5], [21.5, 17.5]]
robot: {radius: 0.2, max_linear_velocity: 1.0, max_angular_velocity: 1.0}
starts: [[2.0, 2.5, 0.0], [2.0, 6.0, 0.0], [2.0, 9.5, 0.0], [2.0, 13.0, 0.0], [2.0, 16.5, 0.0]]
goals: [[36.5, 2.5], [36.5, 6.5], [36.5, 9.5], [36.5, 12.5], [36.5, 16.5]]
# Agents: radius 0.25 m, nominal speed 0.5-0.9 m/s, speed noise 0.1 (WaypointAgent), paths by A*.
agent_defaults: {type: waypoint, radius: 0.25, speed_noise: 0.1, loop: false}
agents:
  - {start: [5.0, 3.0], goal: [33.0, 16.0], speed: 0.8}
  - {start: [33.0, 3.0], goal: [5.0, 16.0], speed: 0.7}
  - {start: [34.0, 6.0], goal: [5.0, 6.0], speed: 0.6}
  - {start: [5.0, 12.5], goal: [34.0, 12.5], speed: 0.9}
  - {start: [35.5, 11.0], goal: [5.0, 9.5], speed: 0.5}
  - {start: [10.0, 1.0], goal: [10.0, 18.0], speed: 0.7}
  - {start: [16.0, 18.0], goal: [16.0, 1.0], speed: 0.8}
  - {start: [22.0, 1.0], goal: [22.0, 15.5], speed: 0.6}
  - {start: [28.0, 18.0], goal: [28.0, 1.0], speed: 0.9}
  - {start: [32.0, 1.0], goal: [32.0, 18.0], speed: 0.5}
  - {start: [8.0, 17.0], goal: [30.0, 2.0], speed: 0.7}
  - {start: [13.0, 9.5], goal: [25.0, 9.5], speed: 0.8}
  - {start: [19.0, 2.5], goal: [19.0, 16.5], speed: 0.6}
  - {start: [26.0, 16.5], goal: [12.0, 6.0], speed: 0.9}
  - {start: [24.0, 12.5], goal: [36.0, 1.5], speed: 0.7}
