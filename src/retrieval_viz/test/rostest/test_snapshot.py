#!/usr/bin/env python3
"""retrieval_viz's ~snapshot on the running simulator: the PNG of the front view is non-trivial and
shows the arm (pixels of its grey) and the cabinet (pixels of its wood); the top and camera views
render; a cube marker on /retrieval/markers appears in its colour while a malformed one beside it is
skipped; bad paths and views are refused with a reason and the node keeps answering."""
import math
import os
import sys
import unittest

import numpy as np
import rospy
import rostest
from PIL import Image
from retrieval_msgs.srv import Snapshot
from visualization_msgs.msg import Marker, MarkerArray

ARM = (0.7, 0.7, 0.75)      # the URDF's "arm" material
WOOD = (0.78, 0.62, 0.42)   # retrieval_viz's cabinet


def coloured(picture, rgb, tolerance=0.04):
    """Pixels whose colour is `rgb` lit by some amount (the renderer scales, never tints)."""
    px = picture.astype(float)
    b = px[..., 2]
    ok = (b > 40) & (px.max(axis=2) < 250)
    with np.errstate(divide="ignore", invalid="ignore"):
        r_b, g_b = px[..., 0] / b, px[..., 1] / b
    return int(np.count_nonzero(ok & (abs(r_b - rgb[0] / rgb[2]) < tolerance * 3) &
                                (abs(g_b - rgb[1] / rgb[2]) < tolerance * 3)))


class SnapshotTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_snapshot")
        rospy.wait_for_service("/retrieval_viz/snapshot", 60.0)
        cls.snapshot = rospy.ServiceProxy("/retrieval_viz/snapshot", Snapshot)
        cls.markers = rospy.Publisher("/retrieval/markers", MarkerArray, queue_size=1, latch=True)
        # Until the cabinet and the arm's tf have reached the node.
        deadline = rospy.Time.now() + rospy.Duration(60.0)
        while not rospy.is_shutdown() and rospy.Time.now() < deadline:
            res = cls.snapshot(path="warmup.png", view="front")
            if res.success and "no tf" not in res.message and "no /cabinet" not in res.message:
                break
            rospy.sleep(0.5)

    def take(self, name, view):
        res = self.snapshot(path=name, view=view)
        self.assertTrue(res.success, res.message)
        self.assertTrue(os.path.isfile(res.path), res.path)
        self.assertTrue(res.path.endswith("/" + name), res.path)
        return res, np.asarray(Image.open(res.path).convert("RGB"))

    def test_1_front_view_shows_the_arm_and_the_cabinet(self):
        res, picture = self.take("front.png", "front")
        self.assertEqual(picture.shape, (720, 1280, 3))
        self.assertNotIn("no tf", res.message)
        self.assertGreater(os.path.getsize(res.path), 10000)
        background = np.count_nonzero((picture == 255).all(axis=2))
        self.assertLess(background, 0.9 * 1280 * 720, "mostly background")
        self.assertGreater(coloured(picture, ARM), 3000, "the arm's grey")
        self.assertGreater(coloured(picture, WOOD), 20000, "the cabinet's wood")
        rospy.loginfo("front view: %d arm pixels, %d cabinet pixels, %.3f s", coloured(picture, ARM),
                      coloured(picture, WOOD), res.render_time)

    def test_2_top_and_camera_views(self):
        _, top = self.take("views/top.png", "top")
        self.assertGreater(coloured(top, WOOD), 20000)
        self.assertGreater(coloured(top, ARM), 1000)
        _, camera = self.take("views/camera.png", "camera")
        self.assertEqual(camera.shape, (720, 1280, 3))
        # From the wrist, the default scene's cabinet fills much of the picture.
        self.assertGreater(coloured(camera, WOOD), 20000)

    def test_3_markers_are_drawn_and_malformed_ones_skipped(self):
        good = Marker(type=Marker.CUBE, action=Marker.ADD, ns="probe", id=0)
        good.header.frame_id = "cabinet"
        good.pose.position.x, good.pose.position.z = 0.25, 0.1
        good.pose.orientation.w = 1.0
        good.scale.x = good.scale.y = good.scale.z = 0.12
        good.color.r, good.color.b, good.color.a = 1.0, 1.0, 1.0  # magenta
        bad = Marker(type=Marker.SPHERE, action=Marker.ADD, ns="probe", id=1)
        bad.header.frame_id = "cabinet"
        bad.pose.position.x = math.nan
        bad.scale.x = bad.scale.y = bad.scale.z = 0.1
        odd = Marker(type=77, action=Marker.ADD, ns="probe", id=2)
        odd.header.frame_id = "cabinet"
        odd.pose.orientation.w = 1.0
        self.markers.publish(MarkerArray(markers=[Marker(action=Marker.DELETEALL), good, bad, odd]))
        deadline = rospy.Time.now() + rospy.Duration(20.0)
        magenta = 0
        while not rospy.is_shutdown() and rospy.Time.now() < deadline and magenta < 500:
            _, picture = self.take("markers.png", "front")
            px = picture.astype(int)
            # Red and blue alike, no green (seen through the cabinet's see-through top: a little wood).
            magenta = int(np.count_nonzero((px[..., 0] > 100) & (px[..., 2] > 100) & (px[..., 1] < 60) &
                                           (abs(px[..., 0] - px[..., 2]) < 40)))
            rospy.sleep(0.3)
        self.assertGreater(magenta, 500, "the cube marker is drawn")
        self.markers.publish(MarkerArray(markers=[Marker(action=Marker.DELETEALL)]))

    def test_4_bad_requests_are_refused_with_a_reason(self):
        for path, view, why in [("../outside.png", "front", "outside"), ("/etc/x.png", "front", "outside"),
                                ("picture.jpg", "front", ".png"), ("", "front", "empty"),
                                ("ok.png", "sideways", "unknown view")]:
            res = self.snapshot(path=path, view=view)
            self.assertFalse(res.success, path)
            self.assertIn(why, res.message)
        self.assertFalse(os.path.exists("/etc/x.png"))
        self.take("after_bad_requests.png", "")


if __name__ == "__main__":
    rostest.rosrun("retrieval_viz", "retrieval_viz_snapshot", SnapshotTest, sys.argv)
