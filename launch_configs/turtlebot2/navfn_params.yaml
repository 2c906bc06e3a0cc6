# Global planner (navfn/NavfnROS), on the global costmap.
NavfnROS:
  allow_unknown: true        # plan through unknown space (a map being explored)
  default_tolerance: 0.0
  visualize_potential: false
