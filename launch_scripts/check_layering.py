#!/usr/bin/env python3
"""The layering rule of DESIGN.md §3, checked on the sources (run by test.sh after the build).

1. No source compiled into a ROS-free core (every *_core library, and the in-process adapters of
   retrieval_sim_adapters), nor any header it includes from the workspace, includes a ROS header:
   the core targets' sources are read from the build tree (catkin_ws/build/<pkg>/CMakeFiles/
   <target>.dir/DependInfo.cmake), so the check follows whatever each CMakeLists puts into its core.
2. Public headers (include/) of every package but retrieval_msgs and retrieval_ros (the message
   conversions every shell shares: ROS's by their job) are core headers: the shells' headers are
   private.
3. No file of retrieval_planner, octomap_fusion or viewpoint_selection outside tests and *_bench
   tools includes a ur5e_bullet_sim (or retrieval_sim_adapters) header.
4. retrieval_core includes nothing of the other packages.

Writes one JUnit file (one case per rule) when --junit is given; exit status 1 on any violation.
usage: check_layering.py WORKSPACE_ROOT [--junit FILE]
"""
import pathlib
import re
import sys
import xml.etree.ElementTree as ET

ROS_INCLUDE = re.compile(
    r'^\s*#\s*include\s*[<"]((ros|actionlib|nodelet|pluginlib|tf|tf2\w*|message_filters|rosbag|image_transport|'
    r'kdl_parser|pcl_conversions|pcl_ros|xmlrpcpp|class_loader|roslib|\w+_msgs|\w+_srvs)/[^>"]*)[>"]', re.M)
INCLUDE = re.compile(r'^\s*#\s*include\s*"([^"]+)"', re.M)
SOURCE_SUFFIXES = {".cpp", ".cc", ".h", ".hpp"}
SIM_PACKAGES = ("ur5e_bullet_sim/", "retrieval_sim_adapters/")
NO_SIM_PACKAGES = ("retrieval_planner", "octomap_fusion", "viewpoint_selection")


def ros_includes(text):
    return [m.group(1) for m in ROS_INCLUDE.finditer(text)]


def core_sources(root):
    """Sources of every ROS-free target, from the dependency lists CMake writes for each target."""
    build = root / "catkin_ws" / "build"
    out = set()
    for info in build.glob("*/CMakeFiles/*.dir/DependInfo.cmake"):
        target = info.parent.name[:-len(".dir")]
        if target.endswith("_core") or target == "retrieval_sim_adapters":
            for path in re.findall(r'"(/[^"]+\.(?:cpp|cc))"', info.read_text()):
                if pathlib.Path(path).is_file():
                    out.add(pathlib.Path(path))
    return out


def workspace_includes(path, root, seen):
    """`path` and every workspace header it includes with quotes, recursively."""
    if path in seen:
        return
    seen.add(path)
    for name in INCLUDE.findall(path.read_text(errors="replace")):
        candidates = [path.parent / name] + [p / "include" / name for p in (root / "src").iterdir()]
        for c in candidates:
            if c.is_file():
                workspace_includes(c.resolve(), root, seen)
                break


def check(root):
    rules = {"core_sources_ros_free": [], "public_headers_ros_free": [], "no_simulator_in_planning": [],
             "retrieval_core_self_contained": []}
    # The pattern itself must catch what it is for (a check that can never fail checks nothing).
    if not ros_includes('#include <ros/ros.h>\n#include "retrieval_msgs/Octomap.h"\n') == ["ros/ros.h",
                                                                                          "retrieval_msgs/Octomap.h"]:
        rules["core_sources_ros_free"].append("the ROS include pattern misses <ros/ros.h> or retrieval_msgs/")
    sources = core_sources(root)
    if not sources:
        rules["core_sources_ros_free"].append("no core target sources found under catkin_ws/build (build first)")
    files = set()
    for s in sources:
        workspace_includes(s.resolve(), root.resolve(), files)
    for f in sorted(files):
        for inc in ros_includes(f.read_text(errors="replace")):
            rules["core_sources_ros_free"].append(f"{f.relative_to(root.resolve())}: #include {inc}")
    src = root / "src"
    for header in sorted(src.glob("*/include/**/*")):
        package = header.relative_to(src).parts[0]
        if header.suffix in SOURCE_SUFFIXES and package not in ("retrieval_msgs", "retrieval_ros"):  # ROS's by job
            for inc in ros_includes(header.read_text(errors="replace")):
                rules["public_headers_ros_free"].append(f"{header.relative_to(root)}: #include {inc}")
    for package in NO_SIM_PACKAGES:
        for f in sorted((src / package).rglob("*")):
            rel = f.relative_to(src / package).as_posix()
            if f.suffix not in SOURCE_SUFFIXES or rel.startswith("test/") or "_bench" in f.name:
                continue
            for inc in INCLUDE.findall(f.read_text(errors="replace")):
                if inc.startswith(SIM_PACKAGES):
                    rules["no_simulator_in_planning"].append(f"src/{package}/{rel}: #include \"{inc}\"")
    others = [p.name + "/" for p in src.iterdir() if p.is_dir() and p.name != "retrieval_core"]
    for f in sorted((src / "retrieval_core").rglob("*")):
        if f.suffix in SOURCE_SUFFIXES and "test" not in f.relative_to(src / "retrieval_core").parts:
            for inc in INCLUDE.findall(f.read_text(errors="replace")):
                if inc.startswith(tuple(others)):
                    rules["retrieval_core_self_contained"].append(f"{f.relative_to(root)}: #include \"{inc}\"")
    return rules, len(files)


def main():
    if len(sys.argv) < 2:
        print(__doc__, file=sys.stderr)
        return 2
    root = pathlib.Path(sys.argv[1])
    rules, checked = check(root)
    failed = 0
    suite = ET.Element("testsuite", name="layering", tests=str(len(rules)))
    for name, violations in rules.items():
        case = ET.SubElement(suite, "testcase", classname="layering", name=name)
        if violations:
            failed += 1
            ET.SubElement(case, "failure", message=f"{len(violations)} violations").text = "\n".join(violations)
            for v in violations:
                print(f"layering: {name}: {v}")
    suite.set("failures", str(failed))
    if "--junit" in sys.argv:
        out = pathlib.Path(sys.argv[sys.argv.index("--junit") + 1])
        out.parent.mkdir(parents=True, exist_ok=True)
        ET.ElementTree(suite).write(out, encoding="utf-8", xml_declaration=True)
    print(f"layering: {checked} core files checked, {failed} of {len(rules)} rules violated")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
