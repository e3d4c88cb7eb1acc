#!/usr/bin/env python3
"""Print what the simulated robot knows and sees: the cabinet box, the detector's class list, one
capture of the wrist camera summarised per object label, and what map fusion made of it (objects
found, coverage). Uses only what a real robot would have (no ground truth)."""
import sys
from collections import Counter

import rospy
import sensor_msgs.point_cloud2 as pc2
from retrieval_msgs.msg import Cabinet, DetectedObjectArray, LabelTable
from retrieval_msgs.srv import Capture, RegionCoverage


def wait_latched(topic, msg_type, timeout):
    try:
        return rospy.wait_for_message(topic, msg_type, timeout=timeout)
    except rospy.ROSException:
        rospy.logfatal("no message on %s within %.0f s: is the simulator running?", topic, timeout)
        sys.exit(1)


def main():
    rospy.init_node("describe_scene", anonymous=True)
    timeout = rospy.get_param("~timeout", 30.0)
    cabinet = wait_latched("/cabinet", Cabinet, timeout)
    table = wait_latched("/label_table", LabelTable, timeout)
    names = {row.label: "%s (%s)" % (row.name, row.object_class) for row in table.labels}
    p = cabinet.pose.position
    print("Cabinet '%s': inner %.2f x %.2f x %.2f m (depth x width x height), walls %.3f m, "
          "front-floor centre at (%.2f, %.2f, %.2f) in world"
          % (cabinet.header.frame_id, cabinet.depth, cabinet.width, cabinet.height, cabinet.wall_thickness,
             p.x, p.y, p.z))
    print("Detector class list: %d objects" % len(table.labels))
    detections = []
    rospy.Subscriber("/detected_objects", DetectedObjectArray, detections.append)
    try:
        rospy.wait_for_service("/sim/capture", timeout=timeout)
        capture = rospy.ServiceProxy("/sim/capture", Capture)()
    except (rospy.ROSException, rospy.ServiceException) as err:
        rospy.logfatal("capture failed: %s", err)
        sys.exit(1)
    if not capture.success:
        rospy.logfatal("capture refused: %s", capture.message)
        sys.exit(1)
    cloud = capture.cloud
    labels = Counter(int(pt[0]) for pt in pc2.read_points(cloud, field_names=("label",), skip_nans=True))
    total = sum(labels.values())
    print("Capture: %dx%d image, %d points in frame '%s'"
          % (capture.camera_info.width, capture.camera_info.height, total, cloud.header.frame_id))
    print("  %6d points on walls and floor" % labels.pop(0, 0))
    for label in sorted(labels):
        print("  %6d points on label %d: %s" % (labels[label], label, names.get(label, "(not in the class list!)")))
    unseen = sorted(set(names) - set(labels))
    if unseen:
        print("  not visible from here: %s" % ", ".join(names[l] for l in unseen))
    report_fusion(detections, cloud.header.stamp, timeout)


def report_fusion(detections, since, timeout):
    """What octomap_fusion made of the capture: its objects (fitted primitives) and the coverage."""
    deadline = rospy.Time.now() + rospy.Duration(timeout)
    while not rospy.is_shutdown() and rospy.Time.now() < deadline:
        if detections and detections[-1].header.stamp >= since:
            break
        rospy.sleep(0.05)
    else:
        print("Fusion: no /detected_objects after the capture (is octomap_fusion running?)")
        return
    objects = detections[-1].objects
    print("Fusion: %d objects in frame '%s'" % (len(objects), detections[-1].header.frame_id))
    for o in objects:
        p = o.pose.position
        print("  label %d %-18s %-16s %-8s at (%.3f, %.3f)  size %.3f x %.3f x %.3f  seen %3.0f%%%s"
              % (o.label, o.name, o.object_class, o.shape, p.x, p.y, o.size.x, o.size.y, o.size.z,
                 100 * o.seen_fraction, "  TARGET" if o.is_target else ""))
    try:
        rospy.wait_for_service("/octomap_fusion/coverage", timeout=timeout)
        cov = rospy.ServiceProxy("/octomap_fusion/coverage", RegionCoverage)(whole_cabinet=True)
        print("Coverage of the cabinet (paper Eq. 1): %.1f %% of %d cells" % (100 * cov.coverage, cov.cells))
    except (rospy.ROSException, rospy.ServiceException) as err:
        print("Coverage: unavailable (%s)" % err)


if __name__ == "__main__":
    main()
