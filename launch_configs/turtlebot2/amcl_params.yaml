# amcl on a TurtleBot2 (navigation.launch): a differential-drive base and a planar laser.
# Frames and the initial pose come from navigation.launch's arguments. Values follow the
# magnitudes turtlebot_navigation uses for the Kobuki (its amcl.launch.xml).
odom_model_type: diff
odom_alpha1: 0.2          # rotation noise from rotation
odom_alpha2: 0.2          # rotation noise from translation
odom_alpha3: 0.2          # translation noise from translation
odom_alpha4: 0.2          # translation noise from rotation
laser_model_type: likelihood_field
laser_max_beams: 60
laser_max_range: -1.0     # the scan's own range_max
laser_z_hit: 0.5
laser_z_rand: 0.5
laser_sigma_hit: 0.2
laser_likelihood_max_dist: 2.0
min_particles: 500
max_particles: 2000
kld_err: 0.05
kld_z: 0.99
update_min_d: 0.25        # m driven between filter updates
update_min_a: 0.2         # rad turned between filter updates
resample_interval: 1
transform_tolerance: 1.0  # s: map -> odom is published this far ahead (move_base looks it up)
recovery_alpha_slow: 0.0
recovery_alpha_fast: 0.0
gui_publish_rate: 10.0
