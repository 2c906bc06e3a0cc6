"""The embedded 2D simulator: segment worlds (or map_server occupancy grids), waypoint and
social-force pedestrians, a LiDAR with real geometry, holonomic and differential-drive
robots, and the Simulator that steps them together (seeded, deterministic).

    from dynamic_gap.sim import World, Lidar, Robot, Simulator, WaypointAgent
    sim = Simulator(World.from_polygons([[(0, -2), (8, -2), (8, 2), (0, 2)]]),
                    [WaypointAgent([(6, -1), (6, 1)], 0.5, loop=False)],
                    Robot("diffdrive", pose=(1, 0, 0)), Lidar(), seed=0)
    obs = sim.step((0.5, 0.0, 0.1), 0.1)
"""

from dynamic_gap.sim.agents import MAX_SPEED, SocialCrowd, SocialForceAgent, WaypointAgent, step_social_force
from dynamic_gap.sim.lidar import Lidar
from dynamic_gap.sim.robot import Robot, integrate_se2
from dynamic_gap.sim.simulator import Observation, Simulator
from dynamic_gap.sim.world import LocalSegments, World, grid_segments, load_map

__all__ = [
    "World", "LocalSegments", "load_map", "grid_segments",
    "WaypointAgent", "SocialForceAgent", "SocialCrowd", "step_social_force", "MAX_SPEED",
    "Lidar", "Robot", "integrate_se2", "Simulator", "Observation",
]
