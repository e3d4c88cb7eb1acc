#!/usr/bin/env python3
"""The short soak of soak.test: every goal ends within its budget, no node dies, every goal cancelled
while it ran ends PREEMPTED, no goal fails for a system reason (a lost node, a timeout on the
driver or fusion), and the summary line is printed (memory growth and success rate are the long
soak's figures: launch_scripts/soak.sh)."""
import unittest

import rospy
import rostest

from soak import Soak


class ShortSoak(unittest.TestCase):
    def test_consecutive_goals_end_cleanly(self):
        soak = Soak(rospy.get_param("~goals"), seed=1, cancel_fraction=rospy.get_param("~cancel_fraction"))
        soak.connect()
        summary = soak.run()
        print(summary["line"])
        self.assertEqual(summary["terminal"], summary["goals"], "goals left running: %s" % summary["line"])
        self.assertEqual(summary["node_deaths"], [], summary["line"])
        cancelled = [r for r in soak.records if r.get("cancelled_while_active")]
        self.assertGreater(len(cancelled), 0, "the seed cancelled no running goal: nothing tested")
        for r in cancelled:
            self.assertEqual(r["state"], "PREEMPTED", "goal %d cancelled while running: %s" % (r["goal"], r))
        for r in soak.records:
            self.assertNotEqual(r.get("reason"), "system", "goal %d: %s" % (r["goal"], r["message"]))


if __name__ == "__main__":
    rospy.init_node("soak_test")
    rostest.rosrun("retrieval_system_tests", "soak", ShortSoak)
