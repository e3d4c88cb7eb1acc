#!/usr/bin/env python3
"""Every listening TCP socket of the ROS master and of every node of the running graph is bound to
a loopback address (see loopback.test)."""
import os
import socket
import struct
import time
import unittest
import xmlrpc.client

import rosgraph
import rosnode
import rospy
import rostest

NODES = ("/sim", "/octomap_fusion", "/viewpoint_selection_manager", "/retrieval_server")
LISTEN = "0A"  # TCP_LISTEN in /proc/net/tcp


def listening_sockets():
    """inode -> (address, port) of every listening TCP socket of this machine (IPv4 and IPv6)."""
    sockets = {}
    for table, family in (("/proc/net/tcp", socket.AF_INET), ("/proc/net/tcp6", socket.AF_INET6)):
        if not os.path.exists(table):
            continue
        with open(table) as f:
            next(f)
            for line in f:
                fields = line.split()
                local, state, inode = fields[1], fields[3], fields[9]
                if state != LISTEN:
                    continue
                hex_address, hex_port = local.split(":")
                raw = bytes.fromhex(hex_address)
                # The kernel prints each 32-bit word in host (little-endian) order.
                raw = b"".join(struct.pack("<I", word) for word in struct.unpack(">%dI" % (len(raw) // 4), raw))
                sockets[inode] = (socket.inet_ntop(family, raw), int(hex_port, 16))
    return sockets


def socket_inodes(pid):
    inodes = set()
    for fd in os.listdir("/proc/%d/fd" % pid):
        try:
            target = os.readlink("/proc/%d/fd/%s" % (pid, fd))
        except OSError:
            continue  # closed meanwhile
        if target.startswith("socket:["):
            inodes.add(target[len("socket:["):-1])
    return inodes


def is_loopback(address):
    return address.startswith("127.") or address == "::1"


class Loopback(unittest.TestCase):
    def test_master_and_every_node_listen_on_loopback_only(self):
        deadline = time.time() + 60
        while time.time() < deadline and not set(NODES) <= set(rosnode.get_node_names()):
            time.sleep(0.5)
        names = rosnode.get_node_names()
        self.assertTrue(set(NODES) <= set(names), "nodes up: %s" % names)
        time.sleep(2.0)  # every node has advertised what it serves
        master = rosgraph.Master(rospy.get_name())
        pids = {"master": master.getPid()}
        for name in names:
            code, _, pid = xmlrpc.client.ServerProxy(rosnode.get_api_uri(master, name)).getPid(rospy.get_name())
            self.assertEqual(code, 1, name)
            pids[name] = pid
        listening = listening_sockets()
        for name, pid in sorted(pids.items()):
            bound = [listening[i] for i in socket_inodes(pid) if i in listening]
            self.assertGreater(len(bound), 0, "%s (pid %d) listens nowhere?" % (name, pid))
            for address, port in bound:
                self.assertTrue(is_loopback(address), "%s (pid %d) listens on %s:%d" % (name, pid, address, port))


if __name__ == "__main__":
    rospy.init_node("loopback_test")
    rostest.rosrun("retrieval_system_tests", "loopback", Loopback)
