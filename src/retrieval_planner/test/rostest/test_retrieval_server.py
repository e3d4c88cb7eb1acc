#!/usr/bin/env python3
"""/retrieve_object on the running system (retrieve.launch): bad goals are aborted with a message
naming what is wrong, a planning goal succeeds with its metrics and a plan whose trajectories chain,
an executing goal leaves the target in the gripper out of the cabinet, and the server answers the
next goal after each; /place_object puts the retrieved target back so that the next executing goal
runs; a goal sent the moment a scene load returns runs on the new scene. Only this test calls the
simulator's ~ground_truth (for evaluation)."""
import os
import sys
import unittest

import actionlib
import rospy
import rostest
import yaml
from actionlib_msgs.msg import GoalStatus
from geometry_msgs.msg import Pose2D
from retrieval_msgs.msg import (LabelTable, PlaceObjectAction, PlaceObjectGoal, RetrieveObjectAction,
                                RetrieveObjectActionResult, RetrieveObjectGoal)
from retrieval_msgs.srv import GenerateScene, Grasp, GroundTruth, LoadScene
from visualization_msgs.msg import MarkerArray

def true_target():
    """The scene's target name, from the simulator's ground truth (evaluation only: the server is
    told the name, as an operator would)."""
    rospy.wait_for_service("/sim/ground_truth", 60.0)
    scene = yaml.safe_load(rospy.ServiceProxy("/sim/ground_truth", GroundTruth)().scene_yaml)
    return [o for o in scene["objects"] if o.get("target")], scene


class RetrievalServerTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_retrieval_server")
        cls.client = actionlib.SimpleActionClient("/retrieve_object", RetrieveObjectAction)
        assert cls.client.wait_for_server(rospy.Duration(120.0)), "no /retrieve_object server"
        cls.feedback = []
        targets, _ = true_target()
        assert len(targets) == 1, "the scene has one target"
        cls.target = targets[0]["name"]
        cls.target_class = targets[0]["class"]
        # Results by goal id from the result topic itself: the client's own state machine can miss
        # the result of a goal the server ends within milliseconds (ros/actionlib#66).
        cls.results = {}
        cls.result_sub = rospy.Subscriber("/retrieve_object/result", RetrieveObjectActionResult,
                                          lambda m: cls.results.__setitem__(m.status.goal_id.id, m))
        deadline = rospy.Time.now() + rospy.Duration(30.0)
        while rospy.Time.now() < deadline and cls.result_sub.get_num_connections() == 0:
            rospy.sleep(0.05)
        rospy.sleep(0.5)  # rospy counts a connection before its transport is up (ros/actionlib#180)

    def wait_for(self, timeout):
        """(state, result) of the goal sent last, from the result topic."""
        goal_id = self.client.gh.comm_state_machine.action_goal.goal_id.id
        deadline = rospy.Time.now() + rospy.Duration(timeout)
        while not rospy.is_shutdown() and rospy.Time.now() < deadline and goal_id not in self.results:
            rospy.sleep(0.01)
        self.assertIn(goal_id, self.results, "no result within %.0f s" % timeout)
        m = self.results[goal_id]
        return m.status.status, m.result

    def send(self, timeout=600.0, **fields):
        goal = RetrieveObjectGoal(**fields)
        self.feedback = []
        self.client.send_goal(goal, feedback_cb=self.feedback.append)
        return self.wait_for(timeout)

    def check_plan(self, res):
        self.assertGreaterEqual(res.views, 1)
        self.assertEqual(res.views, res.ias_views + res.sas_views + res.fas_views)
        self.assertGreaterEqual(res.attempts, 1)
        self.assertEqual(len(res.call_times), res.attempts)
        self.assertGreater(res.planning_time, 0.0)
        self.assertGreaterEqual(res.wall_time, res.planning_time)
        self.assertGreater(res.coverage, 0.0)
        self.assertGreater(res.target_label, 0)
        self.assertEqual(len(res.moves), res.objects_moved)
        self.assertAlmostEqual(sum(m.distance for m in res.moves), res.relocation_distance, places=6)
        for m in res.moves:
            self.assertGreater(m.label, 0)
            self.assertNotEqual(m.label, res.target_label, "the target is not a blocker")
        # pick, place, retreat per move, then target reach and retrieve; each starts where the last ended.
        self.assertEqual(len(res.trajectories), 3 * len(res.moves) + 2)
        self.assertEqual(res.trajectory_names[-2:], ["target reach", "target retrieve"])
        previous = None
        for name, t in zip(res.trajectory_names, res.trajectories):
            self.assertGreaterEqual(len(t.points), 1, name)
            self.assertEqual(t.points[0].time_from_start.to_sec(), 0.0, name)
            times = [p.time_from_start.to_sec() for p in t.points]
            self.assertEqual(times, sorted(set(times)), name + ": times strictly increase")
            if previous is not None:
                gap = max(abs(a - b) for a, b in zip(previous.points[-1].positions, t.points[0].positions))
                self.assertLess(gap, 1e-6, name + " starts where the previous trajectory ended")
            previous = t
        stages = [f.stage for f in self.feedback]
        self.assertIn("ias", stages)
        self.assertIn("planning", stages)

    def test_1_bad_variant_is_aborted(self):
        state, res = self.send(target=self.target, variant="psychic")
        self.assertEqual(state, GoalStatus.ABORTED)
        self.assertFalse(res.success)
        self.assertEqual(res.failure_reason, "invalid_goal")
        self.assertIn("psychic", res.message)

    def test_2_bad_planner_is_aborted(self):
        state, res = self.send(target=self.target, planner="astar")
        self.assertEqual(state, GoalStatus.ABORTED)
        self.assertEqual(res.failure_reason, "invalid_goal")
        self.assertIn("astar", res.message)

    def test_3_unknown_target_is_aborted(self):
        state, res = self.send(target="flux_capacitor")
        self.assertEqual(state, GoalStatus.ABORTED)
        self.assertEqual(res.failure_reason, "invalid_goal")
        self.assertIn("flux_capacitor", res.message)
        self.assertIn("label_table", res.message)
        state, res = self.send(target="")
        self.assertEqual(state, GoalStatus.ABORTED)
        self.assertEqual(res.failure_reason, "invalid_goal")

    def test_3b_ambiguous_class_is_aborted(self):
        table = rospy.wait_for_message("/label_table", LabelTable, 30.0)
        same_class = [row.name for row in table.labels if row.object_class == self.target_class]
        self.assertGreater(len(same_class), 1, "test scene: the target's class has several objects")
        state, res = self.send(target=self.target_class)
        self.assertEqual(state, GoalStatus.ABORTED)
        self.assertEqual(res.failure_reason, "invalid_goal")
        self.assertIn("give one object name", res.message)
        for name in same_class:
            self.assertIn(name, res.message)

    def test_4_planning_goal_succeeds(self):
        state, res = self.send(target=self.target, call_budget=15.0, time_limit=240.0, seed=1, reset_map=True)
        self.assertEqual(state, GoalStatus.SUCCEEDED, "%s: %s" % (res.failure_reason, res.message))
        self.assertTrue(res.success)
        self.assertFalse(res.executed)
        self.check_plan(res)
        # The test scene's target stands behind another object: something must move.
        self.assertGreaterEqual(res.objects_moved, 1)
        markers = rospy.wait_for_message("/retrieval/markers", MarkerArray, 10.0)
        namespaces = {m.ns for m in markers.markers}
        self.assertTrue({"v_target", "moves", "viewpoints"} <= namespaces, namespaces)
        self.assertEqual(len([m for m in markers.markers if m.ns == "moves"]), res.objects_moved)
        self.assertEqual(len([m for m in markers.markers if m.ns == "viewpoints"]), res.views)

    def test_5_executing_goal_retrieves_the_target(self):
        state, res = self.send(target=self.target, call_budget=15.0, time_limit=240.0, seed=1, reset_map=True,
                               execute=True, timeout=900.0)
        self.assertEqual(state, GoalStatus.SUCCEEDED, "%s: %s" % (res.failure_reason, res.message))
        self.assertTrue(res.executed)
        self.assertTrue(res.execution_success, res.execution_message)
        self.check_plan(res)
        self.assertEqual(res.execution_steps_done, res.objects_moved)
        self.assertGreaterEqual(len(res.executed_trajectories), len(res.trajectories))
        self.assertTrue(any(f.stage.startswith("execute: ") for f in self.feedback))
        # Evaluation against the truth: the gripper holds the target, and it is out of the cabinet.
        grasp = rospy.ServiceProxy("/sim/grasp", Grasp)(label=res.target_label)
        self.assertFalse(grasp.success)
        self.assertIn("already holding", grasp.message)
        target, _ = true_target()
        self.assertEqual(len(target), 1)
        self.assertIn(target[0]["name"], grasp.message)
        self.assertLess(target[0]["x"], 0.0, "the target stands out of the cabinet (cabinet frame x < 0)")

    def place(self, timeout=300.0, **fields):
        client = actionlib.SimpleActionClient("/place_object", PlaceObjectAction)
        self.assertTrue(client.wait_for_server(rospy.Duration(30.0)), "no /place_object server")
        client.send_goal(PlaceObjectGoal(**fields))
        self.assertTrue(client.wait_for_result(rospy.Duration(timeout)), "no /place_object result")
        return client.get_state(), client.get_result()

    def test_5b_an_executing_goal_while_the_gripper_holds_is_refused(self):
        state, res = self.send(target=self.target, reset_map=True, execute=True)
        self.assertEqual(state, GoalStatus.ABORTED)
        self.assertEqual(res.failure_reason, "invalid_goal")
        self.assertIn("still holds", res.message)
        self.assertIn("/place_object", res.message)

    def test_5c_place_puts_the_target_back_and_the_next_goal_executes(self):
        # A pose on the floor far outside the cabinet is refused and nothing moves.
        state, res = self.place(at_pose=True, pose=Pose2D(x=-1.0, y=0.0, theta=0.0))
        self.assertEqual(state, GoalStatus.ABORTED)
        self.assertIn("outside the cabinet floor", res.message)
        target, _ = true_target()
        self.assertLess(target[0]["x"], 0.0, "the refused place moved the target")
        # The free spot nearest to where it came from.
        state, res = self.place()
        self.assertEqual(state, GoalStatus.SUCCEEDED, res.message)
        target, scene = true_target()
        self.assertGreater(target[0]["x"], 0.0, "the target stands in the cabinet again")
        self.assertAlmostEqual(target[0]["x"], res.placed.x, places=3)
        self.assertAlmostEqual(target[0]["y"], res.placed.y, places=3)
        grasp = rospy.ServiceProxy("/sim/grasp", Grasp)(label=res.label)
        self.assertNotIn("already holding", grasp.message)
        state, again = self.place()
        self.assertEqual(state, GoalStatus.ABORTED)
        self.assertIn("holds nothing", again.message)
        # The user's next goal, on the map as the place left it, now runs to the end.
        state, res = self.send(target=self.target, call_budget=15.0, time_limit=240.0, seed=1, reset_map=False,
                               execute=True, timeout=900.0)
        self.assertEqual(state, GoalStatus.SUCCEEDED, "%s: %s" % (res.failure_reason, res.message))
        self.assertTrue(res.execution_success, res.execution_message)

    def test_6_a_cancelled_goal_is_preempted(self):
        # DIAS senses until 95 % coverage: long enough to be cancelled after its first capture.
        self.feedback = []
        self.client.send_goal(RetrieveObjectGoal(target=self.target, variant="dias", seed=1, reset_map=True),
                              feedback_cb=self.feedback.append)
        deadline = rospy.Time.now() + rospy.Duration(120.0)
        while not rospy.is_shutdown() and rospy.Time.now() < deadline and not any(f.views >= 1 for f in self.feedback):
            rospy.sleep(0.01)
        self.assertTrue(any(f.views >= 1 for f in self.feedback), "no capture reported")
        self.client.cancel_goal()
        state, res = self.wait_for(120.0)
        self.assertEqual(state, GoalStatus.PREEMPTED)
        self.assertEqual(res.failure_reason, "cancelled")
        self.assertFalse(res.success)

    def test_8_a_goal_right_after_a_scene_load_runs_on_the_new_scene(self):
        """Found when tried as a new user would: ~load_scene then at once a goal ran on the previous
        scene's map (the new /cabinet had not reached fusion; a same-size cabinet did not even reset
        the map). The same scene again (a same-size cabinet, objects back where they started), then a
        scene of another size: each goal, sent the moment the load returns and without ~reset, plans."""
        generate = rospy.ServiceProxy("/sim/generate_scene", GenerateScene)
        for seed in (7, 9):
            loaded = generate(seed=seed, size="small", style="easy", save_path="")
            self.assertTrue(loaded.success, loaded.message)
            target, _ = true_target()
            state, res = self.send(target=target[0]["name"], call_budget=15.0, time_limit=240.0, seed=1,
                                   reset_map=False, execute=False)
            self.assertEqual(state, GoalStatus.SUCCEEDED, "scene %d: %s: %s" % (seed, res.failure_reason, res.message))
            self.check_plan(res)

    def test_9_a_partial_plan_runs_through_ros_and_the_next_round_retrieves(self):
        """The frozen paper-style small scene 7: cells a plan needs are seen only once a blocker
        has moved. The goal executes a partial plan, senses again on the map fusion republished
        after the move, and retrieves the target (in process: Session tests on the same file)."""
        path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "data", "paper_small_7.yaml")
        loaded = rospy.ServiceProxy("/sim/load_scene", LoadScene)(path=path)
        self.assertTrue(loaded.success, loaded.message)
        target, _ = true_target()
        state, res = self.send(target=target[0]["name"], seed=7, reset_map=True, execute=True)
        self.assertEqual(state, GoalStatus.SUCCEEDED, "%s: %s" % (res.failure_reason, res.message))
        self.assertGreaterEqual(res.partial_rounds, 1, res.message)
        self.assertTrue(res.execution_success, res.execution_message)
        # Every relocation of every round ran, and the target left the cabinet in the gripper.
        self.assertGreater(res.execution_steps_done, 0)
        self.assertEqual(res.execution_steps_done, res.objects_moved)
        target, _ = true_target()
        self.assertLess(target[0]["x"], 0.0, "the target stands out of the cabinet (cabinet frame x < 0)")

    def test_9b_views_deep_in_the_cabinet_are_routed_or_chosen_anew(self):
        """Found in the 100-goal soak: on paper scene small 83 with seed 1 the arm found no route to
        IAS's fourth view, deep in the cabinet, and the views chosen anew were its neighbours, 6-12
        cm away and as unreachable: the goal ended target_not_found. The server now names each
        refused view's camera in its later requests, and the nodelet chooses away from them. Once
        IAS aimed at the glimpsed target, its views 34-43 cm deep were refused after RRTConnect's
        4000 iterations and the goal failed again; routes to views now get 24,000 (RouteOptions)."""
        loaded = rospy.ServiceProxy("/sim/generate_scene", GenerateScene)(seed=83, size="small", style="paper",
                                                                          save_path="")
        self.assertTrue(loaded.success, loaded.message)
        target, _ = true_target()
        state, res = self.send(target=target[0]["name"], call_budget=15.0, time_limit=240.0, seed=1,
                               reset_map=True, execute=False)
        self.assertEqual(state, GoalStatus.SUCCEEDED, "%s: %s" % (res.failure_reason, res.message))
        self.check_plan(res)

    def test_7_server_still_answers(self):
        state, res = self.send(target="no_such_thing")
        self.assertEqual(state, GoalStatus.ABORTED)
        self.assertIn("no_such_thing", res.message)


if __name__ == "__main__":
    rostest.rosrun("retrieval_planner", "retrieval_server_rostest", RetrievalServerTest, sys.argv)
