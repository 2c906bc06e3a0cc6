# Overlay for a TurtleBot2 whose only range sensor is its Kinect or Astra, through
# depthimage_to_laserscan (about 58-60 degrees, one beam per image column, NaN wherever the
# camera has no depth: nothing within range, or nearer than its minimum range). Loaded after
# dynamic_gap_planner.yaml by `roslaunch dynamic_gap move_base.launch sensor:=depth_camera`;
# see docs/sensors.md for what the values mean and how to choose them.
perception:
  scan:
    # NaN covers "nothing in range" as well as "too close": neither an obstacle at
    # range_min everywhere (the default, which refuses to move) nor free space. Unknown is free
    # for gap detection up to unknown_range and an obstacle there for the safety filter and
    # the scoring, so the robot plans into it but never further than it has seen. It must be
    # at least max_linear_velocity * horizon + radius * inflation_ratio (0.4 * 5 + 0.225 m
    # here), or every plan into unknown space collides with it.
    nan_means: unknown
    unknown_range: 3.0
    # a dropout of a few columns on a surface is that surface (the default)
    max_fill_beams: 3
