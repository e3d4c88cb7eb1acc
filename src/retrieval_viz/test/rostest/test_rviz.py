#!/usr/bin/env python3
"""Starts a private Xvfb display and RViz on it with rviz/retrieval.rviz (beside the simulator, so
the robot model, tf and topics exist): RViz must still run after ~up_seconds, have subscribed to
the topics of its displays, and its log must hold no error line that RViz with an empty config
does not print as well on this machine (measured in the same run: Debian's rviz asks rospack for
`media_export`, which Debian does not package, whatever the config). A screenshot (xwd) of the
display is kept next to the logs."""
import os
import random
import re
import socket
import subprocess
import sys
import tempfile
import time
import unittest

import rosgraph
import rospy
import rostest

DISPLAY_TOPICS = ["/camera/depth/points", "/octomap/markers", "/viewpoint_selection/markers", "/retrieval/markers"]
EMPTY_CONFIG = "Visualization Manager:\n  Class: \"\"\n  Displays: []\n  Global Options:\n    Fixed Frame: world\n"


def display_taken(number):
    """True when display :number has a lock file or an X server on its abstract socket (servers of
    other sessions on this machine show there even when their /tmp is not ours)."""
    if os.path.exists("/tmp/.X%d-lock" % number):
        return True
    with socket.socket(socket.AF_UNIX) as s:
        try:
            s.connect("\0/tmp/.X11-unix/X%d" % number)
            return True
        except OSError:
            return False


def start_xvfb():
    """Xvfb on a free display picked at random among :100-:999; (process, ':N')."""
    rng = random.Random(os.getpid())
    for _ in range(20):
        number = rng.randint(100, 999)
        if display_taken(number):
            continue
        xvfb = subprocess.Popen(["Xvfb", ":%d" % number, "-screen", "0", "1400x900x24", "-nolisten", "tcp"],
                                stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        deadline = time.time() + 20.0
        while xvfb.poll() is None and time.time() < deadline:
            if os.path.exists("/tmp/.X11-unix/X%d" % number) and display_taken(number):
                return xvfb, ":%d" % number
            time.sleep(0.1)
        xvfb.kill()
        xvfb.wait()
    raise RuntimeError("no Xvfb display could be started")


def error_lines(path):
    """The log's error lines, time stamps taken out so that two runs compare."""
    with open(path) as f:
        lines = f.read().splitlines()
    return [re.sub(r"\[\s*\d+\.\d+\]", "", l).strip() for l in lines if re.search(r"error|fatal", l, re.IGNORECASE)]


class RvizTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_rviz")
        cls.workdir = tempfile.mkdtemp(prefix="retrieval_viz_rviz_")
        cls.xvfb, cls.display = start_xvfb()
        # rviz asks rospack for the packages exporting media_export as its render system starts (none
        # in Debian: rospack logs "no such package media_export"). One cache age for both runs gives
        # both the same rospack state; the empty config's run lasts until rviz is initialised
        # (run_rviz's `ready`), or under load it may end before that line and miss it from the baseline.
        cls.env = dict(os.environ, DISPLAY=cls.display, LIBGL_ALWAYS_SOFTWARE="1", ROS_CACHE_TIMEOUT="3600")

    @classmethod
    def tearDownClass(cls):
        cls.xvfb.terminate()
        cls.xvfb.wait(10)

    def run_rviz(self, config, name, seconds, during=None, ready=False):
        """RViz with `config` for `seconds` (asserting it keeps running; `during` is called at the
        end while it still runs; with `ready`, the seconds count from when its frame is initialised:
        its ~load_config service is up); the path of its log."""
        log_path = os.path.join(self.workdir, name + ".log")
        with open(log_path, "w") as log:
            rviz = subprocess.Popen(["rviz", "-d", config, "__name:=" + name], env=self.env, stdout=log,
                                    stderr=subprocess.STDOUT)
            try:
                if ready:
                    rospy.wait_for_service("/%s/load_config" % name, timeout=120.0)
                deadline = time.time() + seconds
                while time.time() < deadline:
                    self.assertIsNone(rviz.poll(), "rviz exited with %s (log %s)" % (rviz.returncode, log_path))
                    time.sleep(0.2)
                if during:
                    during()
                self.assertIsNone(rviz.poll(), "rviz exited (log %s)" % log_path)
            finally:
                rviz.terminate()
                try:
                    rviz.wait(10)
                except subprocess.TimeoutExpired:
                    rviz.kill()
        return log_path

    def test_rviz_loads_the_config_without_errors_and_stays_up(self):
        config = rospy.get_param("~config")
        self.assertTrue(os.path.isfile(config), config)
        empty = os.path.join(self.workdir, "empty.rviz")
        with open(empty, "w") as f:
            f.write(EMPTY_CONFIG)
        baseline = set(error_lines(self.run_rviz(empty, "rviz_empty_config", 3.0, ready=True)))

        def subscribed():
            _, subscribers, _ = rosgraph.Master("/test_rviz").getSystemState()
            by_rviz = {t for t, nodes in subscribers if "/rviz_under_test" in nodes}
            for topic in DISPLAY_TOPICS:
                self.assertIn(topic, by_rviz, "rviz does not subscribe to %s" % topic)
            subprocess.run("xwd -root -silent > %s" % os.path.join(self.workdir, "rviz.xwd"), shell=True,
                           env=self.env, timeout=20)

        log_path = self.run_rviz(config, "rviz_under_test", rospy.get_param("~up_seconds", 8.0), subscribed)
        with open(log_path) as f:
            rospy.loginfo("rviz log %s:\n%s", log_path, f.read())
        errors = [l for l in error_lines(log_path) if l not in baseline]
        self.assertEqual(errors, [], "errors in the rviz log %s (beyond an empty config's %s)" % (log_path, baseline))


if __name__ == "__main__":
    rostest.rosrun("retrieval_viz", "retrieval_viz_rviz", RvizTest, sys.argv)
