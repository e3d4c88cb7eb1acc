#!/usr/bin/env python3
"""System test of the robot side as retrieve.sh brings it up (see system.test), through ROS only.

The tests run in name order on one running system: first initial active sensing finds the target,
then every kind of bad input is sent to every node, and each test checks that what it sent was
refused with a reason and changed nothing (map, arm, scene). The last test checks that every node is
still up and the system still works."""
import math
import os
import struct
import threading
import unittest

import actionlib
import rosnode
import rospy
import rostest
from geometry_msgs.msg import Point
from retrieval_msgs.msg import (Cabinet, DetectedObjectArray, FollowJointTrajectoryAction,
                                FollowJointTrajectoryGoal, FusionStats)
from retrieval_msgs.srv import Capture, LoadScene, RegionCoverage, SelectViewpoint
from sensor_msgs.msg import JointState, PointCloud2, PointField
from trajectory_msgs.msg import JointTrajectoryPoint

NODES = ("/sim", "/octomap_fusion", "/viewpoint_selection_manager")
CAMERA_FRAME = "camera_depth_optical_frame"
REJECTED = 5  # actionlib_msgs/GoalStatus.REJECTED
SUCCEEDED = 3


class Latest:
    """The newest message of a topic, read from the test thread."""

    def __init__(self, topic, msg_type):
        self._lock = threading.Lock()
        self._msg = None
        self.count = 0
        rospy.Subscriber(topic, msg_type, self._on_msg, queue_size=10)

    def _on_msg(self, msg):
        with self._lock:
            self._msg = msg
            self.count += 1

    def get(self):
        with self._lock:
            return self._msg

    def wait(self, timeout=30.0, newer_than=None):
        deadline = rospy.Time.now() + rospy.Duration(timeout)
        while not rospy.is_shutdown() and rospy.Time.now() < deadline:
            with self._lock:
                if self._msg is not None and (newer_than is None or self.count > newer_than):
                    return self._msg
            rospy.sleep(0.02)
        return None


def wait_until(condition, timeout):
    deadline = rospy.Time.now() + rospy.Duration(timeout)
    while not rospy.is_shutdown() and rospy.Time.now() < deadline:
        if condition():
            return True
        rospy.sleep(0.02)
    return condition()


def xyz_cloud(points, frame=CAMERA_FRAME, label_type=None):
    """A dense PointCloud2 of (x, y, z[, label]) rows, label of the given PointField datatype."""
    fields = [PointField(name=n, offset=4 * i, datatype=PointField.FLOAT32, count=1) for i, n in enumerate("xyz")]
    fmt = "<fff"
    if label_type is not None:
        fields.append(PointField(name="label", offset=12, datatype=label_type, count=1))
        fmt += "f" if label_type == PointField.FLOAT32 else "I"
    msg = PointCloud2()
    msg.header.frame_id = frame
    msg.header.stamp = rospy.Time.now()
    msg.height, msg.width = 1, len(points)
    msg.fields = fields
    msg.is_bigendian = False
    msg.point_step = struct.calcsize(fmt)
    msg.row_step = msg.point_step * msg.width
    msg.is_dense = False
    msg.data = b"".join(struct.pack(fmt, *p) for p in points)
    return msg


class SystemTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("system_test")
        cls.stats = Latest("/octomap_fusion/stats", FusionStats)
        cls.joints = Latest("/joint_states", JointState)
        cls.objects = Latest("/detected_objects", DetectedObjectArray)
        cls.cabinet = Latest("/cabinet", Cabinet)
        cls.cloud_pub = rospy.Publisher("/camera/depth/points", PointCloud2, queue_size=10)
        for service in ("/sim/capture", "/sim/load_scene", "/octomap_fusion/coverage",
                        "/viewpoint_selection/select_viewpoint"):
            rospy.wait_for_service(service, timeout=60.0)
        cls.capture_srv = rospy.ServiceProxy("/sim/capture", Capture)
        cls.load_scene = rospy.ServiceProxy("/sim/load_scene", LoadScene)
        cls.coverage_srv = rospy.ServiceProxy("/octomap_fusion/coverage", RegionCoverage)
        cls.select = rospy.ServiceProxy("/viewpoint_selection/select_viewpoint", SelectViewpoint)
        cls.arm = actionlib.SimpleActionClient("/arm/follow_joint_trajectory", FollowJointTrajectoryAction)
        assert cls.arm.wait_for_server(rospy.Duration(30.0)), "no /arm/follow_joint_trajectory server"
        for latest, name in ((cls.stats, "/octomap_fusion/stats"), (cls.joints, "/joint_states"),
                             (cls.cabinet, "/cabinet")):
            assert latest.wait(30.0) is not None, "nothing on " + name
        # Wait until the subscriber to the cloud topic is connected, so published clouds arrive.
        assert wait_until(lambda: cls.cloud_pub.get_num_connections() > 0, 30.0), "fusion does not subscribe"

    # --- helpers -----------------------------------------------------------------------------------
    def coverage(self):
        res = self.coverage_srv(whole_cabinet=True)
        self.assertTrue(res.success, res.message)
        return res.coverage

    def capture_into_fusion(self, attempts=3):
        """Capture; retry when fusion refuses the cloud (its tf buffer may start after the capture)."""
        for _ in range(attempts):
            before = self.stats.get()
            res = self.capture_srv()
            self.assertTrue(res.success, res.message)
            if wait_until(lambda: self.stats.get().clouds_received > before.clouds_received, 10.0) and \
                    self.stats.get().clouds_inserted > before.clouds_inserted:
                return
        self.fail("fusion refused %d captures in a row" % attempts)

    def joint_positions(self):
        msg = self.joints.get()
        return dict(zip(msg.name, msg.position))

    def send_trajectory(self, names, points):
        goal = FollowJointTrajectoryGoal()
        goal.trajectory.joint_names = names
        for positions, t in points:
            goal.trajectory.points.append(JointTrajectoryPoint(positions=positions,
                                                               time_from_start=rospy.Duration(t)))
        self.arm.send_goal(goal)
        self.assertTrue(self.arm.wait_for_result(rospy.Duration(60.0)), "no result from the driver")
        return self.arm.get_state(), self.arm.get_result()

    def move_to(self, names, positions):
        now = self.joint_positions()
        travel = max(abs(p - now[n]) for n, p in zip(names, positions))
        return self.send_trajectory(names, [(positions, max(1.0, travel / 0.8))])

    def target_seen(self):
        msg = self.objects.get()
        return msg is not None and any(o.is_target for o in msg.objects)

    def assert_refused_cloud(self, cloud, counter, copies=1):
        before = self.stats.get()
        coverage = self.coverage()
        for _ in range(copies):
            self.cloud_pub.publish(cloud)
            rospy.sleep(0.05)
        self.assertTrue(wait_until(lambda: getattr(self.stats.get(), counter) > getattr(before, counter), 15.0),
                        "fusion did not count the cloud as %s" % counter)
        after = self.stats.get()
        self.assertEqual(after.clouds_inserted, before.clouds_inserted)
        self.assertEqual(self.coverage(), coverage, "a refused cloud changed the map")

    def assert_rejected_and_still(self, names, points, words):
        before = self.joint_positions()
        state, result = self.send_trajectory(names, points)
        self.assertEqual(state, REJECTED, "driver accepted an invalid trajectory: %s" % result.error_string)
        self.assertTrue(any(w in result.error_string for w in words),
                        "reason '%s' names none of %s" % (result.error_string, words))
        rospy.sleep(0.3)
        after = self.joint_positions()
        self.assertLess(max(abs(after[n] - before[n]) for n in before), 1e-9, "the arm moved")

    # --- the tests, in order ---------------------------------------------------------------------
    def test_1_the_stack_is_up(self):
        alive = set(rosnode.get_node_names())
        for node in NODES:
            self.assertIn(node, alive)
        self.assertIsNotNone(self.objects.wait(30.0), "nothing on /detected_objects")

    def test_2_initial_active_sensing_over_ros_finds_the_target(self):
        self.capture_into_fusion()  # the view from where the arm stands
        coverages = [self.coverage()]
        views, refusals = 0, 0
        max_views = rospy.get_param("~max_views", 8)
        while not self.target_seen() and views < max_views:
            sel = self.select(mode="coverage")
            self.assertTrue(sel.success, sel.message)
            self.assertGreater(sel.predicted_gain, 0.0)
            state, result = self.move_to(list(sel.joint_solution.name), list(sel.joint_solution.position))
            if state != SUCCEEDED:  # the driver checks the straight joint path; ask for another view
                refusals += 1
                self.assertLess(refusals, 5, "the driver refused 5 selected views: " + result.error_string)
                continue
            self.capture_into_fusion()
            views += 1
            coverages.append(self.coverage())
            self.objects.wait(2.0)
        self.assertTrue(wait_until(self.target_seen, 5.0), "target not detected after %d views" % views)
        self.assertGreater(coverages[-1], coverages[0] if views else 0.0,
                           "coverage did not grow: %s" % coverages)
        rospy.loginfo("IAS over ROS: %d views, coverage %s", views, ["%.3f" % c for c in coverages])

    def test_3_bad_clouds_are_refused_and_leave_the_map_unchanged(self):
        good = [(0.0, 0.0, 0.5, 1)] * 8
        mismatch = xyz_cloud([p[:3] for p in good])
        mismatch.data = mismatch.data[:-12]
        self.assert_refused_cloud(mismatch, "refused_size_mismatch")
        no_xyz = xyz_cloud([p[:3] for p in good])
        for f, name in zip(no_xyz.fields, "abc"):
            f.name = name
        self.assert_refused_cloud(no_xyz, "refused_missing_fields")
        self.assert_refused_cloud(xyz_cloud([(math.nan, math.inf, math.nan)] * 8), "refused_no_valid_points")
        # tf2's MessageFilter holds a cloud it cannot transform yet (tf may still come) until its
        # queue overflows: one more than the queue refuses the oldest.
        queue = rospy.get_param("/octomap_fusion/tf_queue_size")
        self.assert_refused_cloud(xyz_cloud([p[:3] for p in good], frame="no_such_frame"), "refused_unknown_frame",
                                  copies=queue + 1)
        self.assert_refused_cloud(xyz_cloud([p[:3] for p in good], frame=""), "refused_unknown_frame")
        self.assert_refused_cloud(xyz_cloud([(0.0, 0.0, 0.5, 1.0)] * 8, label_type=PointField.FLOAT32),
                                  "refused_label_type")
        self.assert_refused_cloud(xyz_cloud([]), "refused_empty")

    def test_4_invalid_trajectories_are_rejected_and_the_arm_stays(self):
        now = self.joint_positions()
        names = list(now)
        q = [now[n] for n in names]
        self.assert_rejected_and_still(["joint_%d" % i for i in range(6)], [(q, 1.0)], ("joint",))
        self.assert_rejected_and_still(names, [([math.nan] + q[1:], 1.0)], ("finite", "NaN", "nan"))
        self.assert_rejected_and_still(names, [(q, 2.0), (q, 1.0)], ("increasing", "time"))
        self.assert_rejected_and_still(names, [([q[0] + 10.0] + q[1:], 20.0)], ("limit",))

    def test_5_a_broken_scene_file_is_refused_and_the_scene_kept(self):
        cabinet = self.cabinet.get()
        count = self.cabinet.count
        for path, words in ((rospy.get_param("~broken_scene"), ("target",)),
                            ("/nonexistent/scene.yaml", ("nonexistent", "open", "read", "exist"))):
            res = self.load_scene(path=path)
            self.assertFalse(res.success, "the simulator loaded " + path)
            self.assertTrue(any(w in res.message for w in words), res.message)
        rospy.sleep(0.5)
        self.assertEqual(self.cabinet.count, count, "/cabinet was republished after a refused scene")
        self.assertEqual(self.cabinet.get(), cabinet)
        self.assertTrue(self.capture_srv().success, "the simulator cannot capture after a refused scene")

    def test_6_malformed_viewpoint_requests_get_a_clear_error(self):
        nan = Point(math.nan, 0.0, 0.0)
        for request, words in ((dict(mode="sideways"), ("mode",)),
                               (dict(mode="region", box_min=[Point(0.1, 0.1, 0.0)]), ("box",)),
                               (dict(mode="region", box_min=[nan], box_max=[Point(0.3, 0.3, 0.1)]), ("finite",)),
                               (dict(mode="region"), ("empty", "region"))):
            res = self.select(**request)
            self.assertFalse(res.success, "accepted %s" % request)
            self.assertTrue(any(w in res.message for w in words), "%s: '%s'" % (request, res.message))
        self.assertTrue(self.select(mode="coverage").success, "a good request fails after bad ones")

    def test_7_every_node_is_still_up_and_the_system_still_works(self):
        _, unreachable = rosnode.rosnode_ping_all()
        self.assertFalse(set(unreachable) & set(NODES), "nodes down: %s" % unreachable)
        coverage = self.coverage()
        self.capture_into_fusion()
        self.assertGreaterEqual(self.coverage(), coverage)
        self.assertTrue(self.target_seen(), "the target was lost")


if __name__ == "__main__":
    rostest.rosrun("retrieval_system_tests", "system", SystemTest)
