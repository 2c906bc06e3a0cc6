#!/usr/bin/env python3
"""rostest node: every topic an RViz config shows (the enabled displays' Topic and Marker
Topic) is published while the launch file that starts RViz with it runs, with the message
type that display reads. test/python/test_rviz_topics.py checks the same statically, from the
launch files and the sources; this one checks it on the running nodes.

Parameters (private): rviz_config (path of the .rviz file), timeout (wall s to wait for a
message on every topic, 60).
"""

import threading
import time
import unittest

import rospy
import rostest
import yaml

#: The message type each RViz display class subscribes to (rviz's default plugins).
DISPLAY_TYPES = {
    "rviz/LaserScan": "sensor_msgs/LaserScan",
    "rviz/Path": "nav_msgs/Path",
    "rviz/Marker": "visualization_msgs/Marker",
    "rviz/MarkerArray": "visualization_msgs/MarkerArray",
    "rviz/Map": "nav_msgs/OccupancyGrid",
    "rviz/PoseArray": "geometry_msgs/PoseArray",
    "rviz/Pose": "geometry_msgs/PoseStamped",
    "rviz/Polygon": "geometry_msgs/PolygonStamped",
    "rviz/Odometry": "nav_msgs/Odometry",
}


def shown_topics(config_text):
    """(display name, class, topic) of each enabled display that reads a topic."""
    out = []

    def visit(display):
        if not display.get("Enabled", True):
            return
        for key in ("Topic", "Marker Topic"):
            if key in display:
                out.append((display.get("Name"), display.get("Class"), display[key]))
        for child in display.get("Displays", []) or []:
            visit(child)

    for display in yaml.safe_load(config_text)["Visualization Manager"]["Displays"]:
        visit(display)
    return out


class RvizTopicsTest(unittest.TestCase):
    def test_every_shown_topic_is_published_with_the_display_type(self):
        path = rospy.get_param("~rviz_config")
        timeout = float(rospy.get_param("~timeout", 60.0))
        with open(path) as f:
            shown = shown_topics(f.read())
        self.assertGreaterEqual(len(shown), 3, f"{path}: too few topics shown to check anything")
        unknown = sorted({cls for _, cls, _ in shown if cls not in DISPLAY_TYPES})
        self.assertFalse(unknown, f"display classes without a known message type: {unknown}")

        lock = threading.Lock()
        received = {}  # topic -> message type of the first message

        def keep(topic):
            def callback(msg):
                with lock:
                    received.setdefault(topic, msg._connection_header["type"])
            return callback

        # AnyMsg: a topic published with another type than the display's still arrives here,
        # so the type check below can name it.
        subscribers = [rospy.Subscriber(topic, rospy.AnyMsg, keep(topic)) for _, _, topic in shown]
        deadline = time.monotonic() + timeout
        while not rospy.is_shutdown() and time.monotonic() < deadline:
            with lock:
                if all(topic in received for _, _, topic in shown):
                    break
            time.sleep(0.1)
        for s in subscribers:
            s.unregister()
        with lock:
            missing = [f"{name}: {topic}" for name, _, topic in shown if topic not in received]
            wrong = [f"{name}: {topic} is {received[topic]}, the display reads {DISPLAY_TYPES[cls]}"
                     for name, cls, topic in shown if topic in received and received[topic] != DISPLAY_TYPES[cls]]
        self.assertFalse(missing + wrong, f"{path}: shown but nothing published within {timeout:.0f} s: {missing}; "
                                          f"published with another type: {wrong}")
        rospy.loginfo("rviz_topics_checker: %d topics of %s published: %s", len(shown), path,
                      ", ".join(topic for _, _, topic in shown))


if __name__ == "__main__":
    rospy.init_node("rviz_topics_checker")
    rostest.rosrun("dynamic_gap", "rviz_topics_checker", RvizTopicsTest)
