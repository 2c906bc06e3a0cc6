"""The benchmark's second agent model: people who see the robot and give way.

``reacting(agent)`` turns an open-loop :class:`WaypointAgent` into a
:class:`SocialForceAgent` that walks the same route at its nominal speed, from the same
starting point, but is pushed by the other agents, the walls and the robot (the robot is one
of the social forces, ``robot_strength`` 3 m/s^2 with the agents' range 0.35 m; the other
parameters are SocialForceAgent's defaults: relaxation time 0.5 s, agent repulsion 4 m/s^2,
walls 5 m/s^2 over 0.15 m). A looped route stays a loop; a back-and-forth route (``loop``
false) becomes the loop there and back (A B C -> A B C B). Speed noise is not applied: the
reaction is the variation.
"""

from __future__ import annotations

import numpy as np

from dynamic_gap.sim.agents import SocialForceAgent, WaypointAgent

AGENT_MODELS = ("open_loop", "reacting")


def reacting(agent: WaypointAgent, robot_strength: float = 3.0) -> SocialForceAgent:
    """The reacting counterpart of an open-loop agent (see the module docstring)."""
    path = agent.path
    route = path if agent.loop or len(path) < 3 else np.vstack([path, path[-2:0:-1]])
    # where the open-loop agent starts on that closed route, and the vertex it heads for
    looped = WaypointAgent(route, agent.speed, radius=agent.radius, speed_noise=0.0, loop=True,
                           offset=agent.offset if agent.loop else agent.offset % (2.0 * agent.length))
    if len(route) < 2 or looped.length <= 0.0:
        return SocialForceAgent(route[:1], agent.speed, radius=agent.radius, start=route[0],
                                robot_strength=robot_strength)
    nxt = looped.next_vertex()
    goals = np.vstack([route[nxt:], route[:nxt]])
    return SocialForceAgent(goals, agent.speed, radius=agent.radius, start=looped.position, loop=True,
                            max_speed=agent.max_speed, robot_strength=robot_strength)


__all__ = ["AGENT_MODELS", "reacting"]
