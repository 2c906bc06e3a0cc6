<library path="lib/libdynamic_gap_planner">
  <class name="dynamic_gap/DynamicGapPlanner" type="dynamic_gap_ros::DynamicGapPlanner"
         base_class_type="nav_core::BaseLocalPlanner">
    <description>
      Dynamic Gap: a gap-based local planner for mobile robots among moving people
      (scan-based perception with gap tracking, gap tubes, pursuit-guidance feasibility).
    </description>
  </class>
</library>
