#!/usr/bin/env python3
"""Every node by plain rosrun into a bare master (issue 14; see rosrun.test).

The master rostest starts holds nothing but this test. The test itself rosruns the driver, map
fusion, the viewpoint_selection nodelet (standalone) and the retrieval server, with their defaults
(no parameter set anywhere), one after another in a shuffled order with a pause between, so that
each node starts before some of what it needs exists. Then:
  1. a goal with only the target and execute set ends SUCCEEDED on the driver's default scene, the
     driver set /robot_description and is the one publisher of the arm's tf, and the viewpoint
     nodelet chose every view the retrieval took (its ~markers show a chosen view per request);
  2. without octomap_fusion, a goal ends (ABORTED) within its time limit with a message that names
     octomap_fusion and how to start it;
  3. the same without the viewpoint nodelet.
Each test starts its own set of nodes and stops them at its end."""
import os
import random
import signal
import subprocess
import tempfile
import threading
import time
import unittest

import actionlib
import rosgraph
import rospy
import rostest
from actionlib_msgs.msg import GoalStatus
from retrieval_msgs.msg import RetrieveObjectAction, RetrieveObjectActionResult, RetrieveObjectGoal
from visualization_msgs.msg import MarkerArray

NODES = {
    "sim": ["rosrun", "ur5e_bullet_sim", "ur5e_bullet_sim_node"],
    "octomap_fusion": ["rosrun", "octomap_fusion", "octomap_fusion_node"],
    "viewpoint_selection": ["rosrun", "nodelet", "nodelet", "standalone",
                            "viewpoint_selection/ViewpointSelectionNodelet", "__name:=viewpoint_selection"],
    "retrieval_server": ["rosrun", "retrieval_planner", "retrieval_server"],
}
START_PAUSE = 3.0  # s between two starts: the earlier nodes wait for the later ones meanwhile
TARGET = "apple"   # the default scene's target class (one apple)


class Nodes:
    """Nodes started by rosrun in a given order, their output kept in files; stopped by SIGINT."""

    def __init__(self, names, seed):
        self.order = list(names)
        random.Random(seed).shuffle(self.order)
        self.dir = tempfile.mkdtemp(prefix="rosrun_test_")
        self.procs = {}
        rospy.loginfo("rosrun order (seed %d): %s", seed, ", ".join(self.order))
        for i, name in enumerate(self.order):
            if i > 0:
                time.sleep(START_PAUSE)
            log = open(os.path.join(self.dir, name + ".log"), "w")
            self.procs[name] = (subprocess.Popen(NODES[name], stdout=log, stderr=subprocess.STDOUT), log)

    def exited(self):
        return {n: p.returncode for n, (p, _) in self.procs.items() if p.poll() is not None}

    def logs(self):
        out = []
        for name, (_, log) in self.procs.items():
            log.flush()
            with open(log.name) as f:
                out.append("--- %s (last lines) ---\n%s" % (name, "".join(f.readlines()[-25:])))
        return "\n".join(out)

    def stop(self):
        for proc, _ in self.procs.values():
            if proc.poll() is None:
                proc.send_signal(signal.SIGINT)
        deadline = time.time() + 15.0
        for proc, log in self.procs.values():
            try:
                proc.wait(max(0.1, deadline - time.time()))
            except subprocess.TimeoutExpired:
                proc.kill()
                proc.wait()
            log.close()


class RosrunTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("rosrun_test")
        cls.seed = rospy.get_param("~order_seed", 14)
        cls.results = {}
        cls.result_sub = rospy.Subscriber("/retrieve_object/result", RetrieveObjectActionResult,
                                          lambda m: cls.results.__setitem__(m.status.goal_id.id, m))
        cls.chosen = 0  # viewpoint nodelet marker arrays that show a chosen view
        cls.lock = threading.Lock()
        rospy.Subscriber("/viewpoint_selection/markers", MarkerArray, cls.on_markers, queue_size=100)

    @classmethod
    def on_markers(cls, msg):
        if any(m.ns.startswith("viewpoint_") for m in msg.markers):
            with cls.lock:
                cls.chosen += 1

    def setUp(self):
        self.nodes = None

    def tearDown(self):
        if self.nodes is not None:
            self.nodes.stop()

    def start(self, names, seed):
        self.nodes = Nodes(names, seed)

    def send(self, goal, timeout):
        """(state, result, seconds from sending to the result) of one goal, from the result topic (the
        client's own state machine can miss a result sent within milliseconds, ros/actionlib#66)."""
        client = actionlib.SimpleActionClient("/retrieve_object", RetrieveObjectAction)
        self.assertTrue(client.wait_for_server(rospy.Duration(120.0)),
                        "no /retrieve_object server\n" + self.nodes.logs())
        deadline = time.time() + 30.0
        while time.time() < deadline and self.result_sub.get_num_connections() == 0:
            time.sleep(0.05)
        time.sleep(0.5)  # rospy counts a connection before its transport is up (ros/actionlib#180)
        sent = time.time()
        client.send_goal(goal)
        goal_id = client.gh.comm_state_machine.action_goal.goal_id.id
        while not rospy.is_shutdown() and time.time() < sent + timeout and goal_id not in self.results:
            time.sleep(0.05)
        self.assertIn(goal_id, self.results, "no result within %.0f s\n%s" % (timeout, self.nodes.logs()))
        m = self.results[goal_id]
        rospy.loginfo("result after %.1f s (%s): %s", time.time() - sent, m.result.failure_reason or "success",
                      m.result.message)
        return m.status.status, m.result, time.time() - sent

    def test_1_every_node_by_rosrun_in_shuffled_order_retrieves_the_target(self):
        self.assertFalse(rospy.has_param("/robot_description"), "the master is not bare")
        self.start(NODES, self.seed)
        with self.lock:
            chosen_before = self.chosen
        state, res, _ = self.send(RetrieveObjectGoal(target=TARGET, execute=True), 900.0)
        logs = self.nodes.logs()
        self.assertEqual(state, GoalStatus.SUCCEEDED, "%s: %s\n%s" % (res.failure_reason, res.message, logs))
        self.assertTrue(res.success and res.executed and res.execution_success, res.execution_message)
        self.assertEqual(self.nodes.exited(), {}, "a node exited\n" + logs)
        self.assertTrue(rospy.has_param("/robot_description"), "the driver did not set /robot_description")
        tf_publishers = [nodes for topic, nodes in rosgraph.Master("/rosrun_test").getSystemState()[0]
                         if topic == "/tf"]
        self.assertEqual(tf_publishers, [["/sim"]], "the arm's tf comes from the driver alone")
        rospy.sleep(1.0)  # the last markers in flight
        with self.lock:
            chosen = self.chosen - chosen_before
        self.assertGreaterEqual(res.views, 1)
        self.assertGreaterEqual(chosen, res.views, "the viewpoint nodelet chose fewer views than were taken")

    def assert_names_missing(self, left_out, words):
        self.start([n for n in NODES if n != left_out], self.seed + len(left_out))
        time_limit = 60.0
        state, res, took = self.send(RetrieveObjectGoal(target=TARGET, execute=True, time_limit=time_limit),
                                     time_limit + 30.0)
        self.assertEqual(state, GoalStatus.ABORTED, res.message)
        self.assertLess(took, time_limit + 5.0, "the goal outlived its time limit")
        for w in words:
            self.assertIn(w, res.message, "the message does not name the missing node")

    def test_2_without_fusion_the_goal_names_it(self):
        self.assert_names_missing("octomap_fusion", ["octomap_fusion", "rosrun octomap_fusion octomap_fusion_node"])

    def test_3_without_the_viewpoint_nodelet_the_goal_names_it(self):
        self.assert_names_missing("viewpoint_selection",
                                  ["viewpoint_selection", "/viewpoint_selection/select_viewpoint",
                                   "ViewpointSelectionNodelet"])


if __name__ == "__main__":
    rostest.rosrun("retrieval_system_tests", "rosrun", RosrunTest)
