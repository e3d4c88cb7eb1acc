#!/usr/bin/env python3
"""Faults mid-goal (faults.test: retrieve.launch with every robot-side node respawned by roslaunch):
the driver, the fusion node and the viewpoint nodelet killed (SIGKILL) one at a time while an
executing /retrieve_object goal runs, and the driver paused (SIGSTOP) for 2 s, a gap in its joint
states and tf. A goal whose node vanished ends ABORTED within a bound with a message naming that
node; the goal after the restart succeeds (the viewpoint nodelet chooses every view of a goal, so it
is one of them). The paused driver's goal succeeds. Reads ~ground_truth only to name the target."""
import os
import signal
import time
import unittest
import xmlrpc.client

import actionlib
import rosgraph
import rosnode
import rospy
import rostest
import yaml
from actionlib_msgs.msg import GoalStatus
from retrieval_msgs.msg import RetrieveObjectAction, RetrieveObjectGoal
from retrieval_msgs.srv import GenerateScene, GroundTruth

SCENE = dict(seed=7, size="small", style="easy")  # the scene faults.test starts with (a restarted driver loads it again)
ABORT_BOUND = 30.0  # s from the kill to the goal's end


def node_pid(name):
    master = rosgraph.Master(rospy.get_name())
    code, _, pid = xmlrpc.client.ServerProxy(rosnode.get_api_uri(master, name, skip_cache=True)).getPid(rospy.get_name())
    return pid if code == 1 else None


def wait_for_new_pid(name, old, timeout=60.0):
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        try:
            pid = node_pid(name)
            if pid and pid != old:
                return pid
        except Exception:  # not (yet) registered again, or its old registration refuses
            pass
        time.sleep(0.2)
    return None


class Faults(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.client = actionlib.SimpleActionClient("/retrieve_object", RetrieveObjectAction)
        assert cls.client.wait_for_server(rospy.Duration(120.0)), "no /retrieve_object server"

    def tearDown(self):
        # Never leave a goal running into the next test.
        if self.client.get_state() in (GoalStatus.PENDING, GoalStatus.ACTIVE):
            self.client.cancel_goal()
            self.client.wait_for_result(rospy.Duration(60.0))

    def load_scene(self):
        rospy.wait_for_service("/sim/generate_scene", 60.0)
        res = rospy.ServiceProxy("/sim/generate_scene", GenerateScene)(save_path="", **SCENE)
        self.assertTrue(res.success, res.message)
        scene = yaml.safe_load(rospy.ServiceProxy("/sim/ground_truth", GroundTruth)().scene_yaml)
        return next(o["name"] for o in scene["objects"] if o.get("target"))

    def start_goal(self, target):
        self.feedback = []
        self.client.send_goal(RetrieveObjectGoal(target=target, execute=True, reset_map=True, time_limit=120.0,
                                                 call_budget=15.0, seed=1),
                              feedback_cb=lambda f: self.feedback.append(f.stage))

    def wait_for_stage(self, prefix, timeout=240.0):
        end = time.monotonic() + timeout
        while time.monotonic() < end:
            if any(s.startswith(prefix) for s in self.feedback):
                return
            self.assertIn(self.client.get_state(), (GoalStatus.PENDING, GoalStatus.ACTIVE),
                          "the goal ended before '%s': %s" % (prefix, self.client.get_goal_status_text()))
            time.sleep(0.02)
        self.fail("no '%s' feedback within %.0f s (seen: %s)" % (prefix, timeout, self.feedback))

    def succeeds(self, target, timeout=600.0):
        self.start_goal(target)
        self.assertTrue(self.client.wait_for_result(rospy.Duration(timeout)), "the goal did not end")
        res = self.client.get_result()
        self.assertEqual(self.client.get_state(), GoalStatus.SUCCEEDED, "%s: %s" % (res.failure_reason, res.message))
        self.assertTrue(res.execution_success, res.execution_message)

    def kill_mid_goal(self, node, stage, named):
        """Kills `node` once the goal's feedback reaches `stage`; the goal must end ABORTED within
        ABORT_BOUND naming it; the node comes back (roslaunch respawns it) and the next goal succeeds."""
        target = self.load_scene()
        pid = node_pid(node)
        self.start_goal(target)
        self.wait_for_stage(stage)
        self.assertEqual(self.client.get_state(), GoalStatus.ACTIVE, "the goal was not running at the kill")
        os.kill(pid, signal.SIGKILL)
        killed = time.monotonic()
        self.assertTrue(self.client.wait_for_result(rospy.Duration(ABORT_BOUND + 30.0)), "no result: a hang")
        took = time.monotonic() - killed
        res = self.client.get_result()
        self.assertEqual(self.client.get_state(), GoalStatus.ABORTED, res.message)
        self.assertEqual(res.failure_reason, "system")
        self.assertIn(named, res.message)
        self.assertLess(took, ABORT_BOUND, "ended %.1f s after the kill: %s" % (took, res.message))
        rospy.loginfo("faults: %s killed at '%s': ABORTED after %.1f s: %s", node, stage, took, res.message)
        self.assertIsNotNone(wait_for_new_pid(node, pid), "%s was not restarted" % node)
        self.succeeds(self.load_scene())

    def test_1_driver_killed_while_the_arm_moves(self):
        self.kill_mid_goal("/sim", "execute:", "the driver /sim")

    def test_2_fusion_killed_while_sensing(self):
        self.kill_mid_goal("/octomap_fusion", "sas", "octomap_fusion")

    def test_3_viewpoint_nodelet_killed_while_sensing(self):
        """Its manager killed (the nodelet's process; the loader, its bond broken, exits; both respawn)
        while the goal chooses its views through the nodelet."""
        self.kill_mid_goal("/viewpoint_selection_manager", "sas", "the viewpoint_selection nodelet")

    def test_4_driver_paused_for_2_s_is_survived(self):
        target = self.load_scene()
        pid = node_pid("/sim")
        self.start_goal(target)
        self.wait_for_stage("sas")
        os.kill(pid, signal.SIGSTOP)
        time.sleep(2.0)
        os.kill(pid, signal.SIGCONT)
        self.assertTrue(self.client.wait_for_result(rospy.Duration(600.0)), "the goal did not end")
        res = self.client.get_result()
        self.assertEqual(self.client.get_state(), GoalStatus.SUCCEEDED, "%s: %s" % (res.failure_reason, res.message))
        self.assertEqual(node_pid("/sim"), pid, "the driver was restarted")


if __name__ == "__main__":
    rospy.init_node("faults_test")
    rostest.rosrun("retrieval_system_tests", "faults", Faults)
