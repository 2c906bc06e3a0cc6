"""The planner variants the benchmarks compare, by the names used in their JSON."""

from __future__ import annotations

from dynamic_gap._core import PlannerConfig, PlannerMode, RobotModel

#: Weight of the relative-velocity cost in "dgap+social" (Experiment Five's variant).
SOCIAL_WEIGHT = 1.0

PLANNERS = ("dgap+", "dgap+social", "dgap", "static-gap")
ROBOTS = {"holonomic": RobotModel.HOLONOMIC, "diffdrive": RobotModel.DIFFERENTIAL_DRIVE}


def planner_config(planner: str, robot: str = "holonomic", base: PlannerConfig | None = None) -> PlannerConfig:
    """A PlannerConfig for a benchmark planner name and robot name, on top of `base`."""
    if planner not in PLANNERS:
        raise ValueError(f"planner must be one of {', '.join(PLANNERS)} (got {planner!r})")
    if robot not in ROBOTS:
        raise ValueError(f"robot must be one of {', '.join(ROBOTS)} (got {robot!r})")
    c = base if base is not None else PlannerConfig()
    c.mode = {"dgap": PlannerMode.DYNAMIC_GAP, "static-gap": PlannerMode.STATIC_GAP}.get(
        planner, PlannerMode.DYNAMIC_GAP_PLUS)
    scoring = c.scoring
    scoring.social_weight = SOCIAL_WEIGHT if planner == "dgap+social" else 0.0
    c.scoring = scoring
    r = c.robot
    r.model = ROBOTS[robot]
    c.robot = r
    c.validate()
    return c
