#!/usr/bin/env python3
"""Print what the simulated robot knows and sees: the cabinet box, the detector's class list, one
capture of the wrist camera summarised per object label, and what map fusion made of it (objects
found, coverage). Uses only what a real robot would have (no ground truth)."""
import sys
from collections import Counter

import rospy
import sensor_msgs.point_cloud2 as pc2
from retrieval_msgs.msg import Cabinet, DetectedObjectArray, FusionStats, LabelTable, Octomap
from retrieval_msgs.srv import Capture, RegionCoverage

REFUSAL_COUNTERS = ("refused_no_cabinet", "refused_empty", "refused_size_mismatch", "refused_missing_fields",
                    "refused_label_type", "refused_unknown_frame", "refused_stale", "refused_no_valid_points")


def fatal(text, *args):
    rospy.logfatal(text, *args)
    sys.exit(1)


def wait_latched(topic, msg_type, timeout):
    try:
        return rospy.wait_for_message(topic, msg_type, timeout=timeout)
    except rospy.ROSException:
        fatal("no message on %s within %.0f s: are the simulator and octomap_fusion running?", topic, timeout)


class FusionWatch:
    """Follows octomap_fusion's counters, to tell whether a capture was inserted or refused (and why)."""

    def __init__(self):
        self.stats = None
        rospy.Subscriber("/octomap_fusion/stats", FusionStats, self._on_stats)

    def _on_stats(self, msg):
        self.stats = msg

    def wait_for_verdict(self, before, timeout):
        deadline = rospy.Time.now() + rospy.Duration(timeout)
        while not rospy.is_shutdown() and rospy.Time.now() < deadline:
            s = self.stats
            if s is not None and before is not None and s.clouds_received > before.clouds_received:
                if s.clouds_inserted > before.clouds_inserted:
                    return None
                return ", ".join(c for c in REFUSAL_COUNTERS if getattr(s, c) > getattr(before, c)) or "unknown"
            rospy.sleep(0.05)
        return "no verdict within %.0f s" % timeout


def capture_into_fusion(watch, timeout, attempts=3):
    """Capture; when fusion refuses the cloud (e.g. its tf buffer started after the capture), retry."""
    rospy.wait_for_service("/sim/capture", timeout=timeout)
    capture = rospy.ServiceProxy("/sim/capture", Capture)
    for attempt in range(1, attempts + 1):
        before = watch.stats
        try:
            res = capture()
        except rospy.ServiceException as err:
            fatal("capture failed: %s", err)
        if not res.success:
            fatal("capture refused: %s", res.message)
        refusal = watch.wait_for_verdict(before, 5.0)
        if refusal is None:
            return res, True
        print("(fusion did not insert capture %d: %s%s)" % (attempt, refusal, "; retrying" if attempt < attempts else ""))
    return res, False


def print_capture(res, names):
    labels = Counter(int(pt[0]) for pt in pc2.read_points(res.cloud, field_names=("label",), skip_nans=True))
    print("Capture: %dx%d image, %d points in frame '%s'"
          % (res.camera_info.width, res.camera_info.height, sum(labels.values()), res.cloud.header.frame_id))
    print("  %6d points on walls and floor" % labels.pop(0, 0))
    for label in sorted(labels):
        print("  %6d points on label %d: %s" % (labels[label], label, names.get(label, "(not in the class list!)")))
    unseen = sorted(set(names) - set(labels))
    if unseen:
        print("  not visible from here: %s" % ", ".join(names[l] for l in unseen))


def print_fusion(timeout):
    objects = wait_latched("/detected_objects", DetectedObjectArray, timeout)
    print("Fusion: %d objects in frame '%s'" % (len(objects.objects), objects.header.frame_id))
    for o in objects.objects:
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
    # Clouds are not latched: capture only once fusion has its map (it publishes one after /cabinet).
    wait_latched("/octomap_binary", Octomap, timeout)
    watch = FusionWatch()
    wait_latched("/octomap_fusion/stats", FusionStats, timeout)
    res, inserted = capture_into_fusion(watch, timeout)
    print_capture(res, names)
    if not inserted:
        fatal("octomap_fusion refused every capture")
    print_fusion(timeout)


if __name__ == "__main__":
    main()
