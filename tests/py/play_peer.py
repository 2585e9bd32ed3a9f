"""Cyclone DDS peer for `reflex-nav replay --publish`: subscribes to /pose, /obstacles,
/step and /clock and prints, as one JSON document, what it received (floats as the bits
of their f64, "f64:<hex>", so comparisons are exact) once `--count` messages arrived on
/pose and /step together, or after `--timeout` seconds.

Usage: play_peer.py DOMAIN --count N [--timeout S]
"""

import json
import os
import struct
import sys
import time
from dataclasses import dataclass

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from ros_msgs import (BEST_EFFORT, RELIABLE, CircleObstacleArray, PoseStamped,  # noqa: E402
                      StepCommand)

from cyclonedds.core import Listener  # noqa: E402
from cyclonedds.domain import DomainParticipant  # noqa: E402
from cyclonedds.idl import IdlStruct  # noqa: E402
import cyclonedds.idl.annotations as annotate  # noqa: E402
from cyclonedds.idl.types import int32, uint32  # noqa: E402
from cyclonedds.sub import DataReader  # noqa: E402
from cyclonedds.topic import Topic  # noqa: E402


@dataclass
@annotate.final
class Clock(IdlStruct, typename="rosgraph_msgs::msg::dds_::Clock_"):
    sec: int32 = 0
    nanosec: uint32 = 0


def f(v):
    return "f64:%016x" % struct.unpack("<Q", struct.pack("<d", v))[0]


def main(argv):
    domain = int(argv[1])
    count = int(argv[argv.index("--count") + 1])
    timeout = float(argv[argv.index("--timeout") + 1]) if "--timeout" in argv else 30.0
    dp = DomainParticipant(domain)
    got = {"pose": [], "step": [], "obstacles": [], "clock": []}

    def on(name, conv):
        class L(Listener):
            def on_data_available(self, reader):
                for s in reader.take(N=100):
                    got[name].append(conv(s))
        return L()

    pose = lambda s: {"sec": s.header.stamp.sec, "nanosec": s.header.stamp.nanosec,
                      "x": f(s.pose.position.x), "y": f(s.pose.position.y)}
    step = lambda s: {"sec": s.header.stamp.sec, "nanosec": s.header.stamp.nanosec,
                      "x": f(s.target.x), "y": f(s.target.y), "mode": s.mode}
    obst = lambda s: {"n": len(s.obstacles)}
    clock = lambda s: s.sec * 1_000_000_000 + s.nanosec
    readers = [
        DataReader(dp, Topic(dp, "rt/pose", PoseStamped), qos=BEST_EFFORT, listener=on("pose", pose)),
        DataReader(dp, Topic(dp, "rt/step", StepCommand), qos=RELIABLE, listener=on("step", step)),
        DataReader(dp, Topic(dp, "rt/obstacles", CircleObstacleArray), qos=BEST_EFFORT,
                   listener=on("obstacles", obst)),
        DataReader(dp, Topic(dp, "rt/clock", Clock), qos=BEST_EFFORT, listener=on("clock", clock)),
    ]
    print("ready", file=sys.stderr, flush=True)
    end = time.time() + timeout
    while time.time() < end and len(got["pose"]) + len(got["step"]) < count:
        time.sleep(0.05)
    time.sleep(0.3)
    del readers
    json.dump(got, sys.stdout)


if __name__ == "__main__":
    main(sys.argv)
