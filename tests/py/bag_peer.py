"""Independent bag peers for reflex-nav's tests: rosbags and mcap-ros2-support.

Readers print one JSON document on stdout:
  {"messages": [{"topic", "type", "log_time", "value"}...], "error": null|str, ...}
Writers write a bag and print the same document for what they wrote.
Values are plain JSON; every float is "f64:<16 hex digits of its bits>" so that
comparisons are exact.

Usage:
  bag_peer.py read-rosbags PATH            (bag directory or bare .mcap, via AnyReader)
  bag_peer.py read-mcap FILE [--linear]    (mcap + mcap_ros2 decoder; --linear for unfinished files)
  bag_peer.py write-rosbags DIR VERSION N [mcap|sqlite3]  (rosbag2 bag directory)
  bag_peer.py write-mcap FILE N [zstd|lz4|none]  (bare .mcap via mcap_ros2.writer)
  bag_peer.py write-scene rosbags|mcap PATH N  (the node's inputs: /goal_pose, then N times
      /obstacles and /pose at 10 Hz; rosbags: a rosbag2 directory, mcap: a bare .mcap)
"""

import dataclasses
import json
import struct
import sys
from pathlib import Path


def plain(v):
    if isinstance(v, bool) or v is None or isinstance(v, (int, str)):
        return v
    if isinstance(v, float):
        return "f64:%016x" % struct.unpack("<Q", struct.pack("<d", v))[0]
    if isinstance(v, (bytes, bytearray)):
        return list(v)
    if hasattr(v, "tolist"):
        return plain(v.tolist())
    if isinstance(v, (list, tuple)):
        return [plain(x) for x in v]
    if isinstance(v, dict):
        return {k: plain(x) for k, x in v.items()}
    if dataclasses.is_dataclass(v):
        # ROS 2 field names start with a lower-case letter; constants (MODE_...) do not.
        return {
            f.name: plain(getattr(v, f.name))
            for f in dataclasses.fields(v)
            if f.name[0].islower()
        }
    slots = getattr(type(v), "__slots__", None)
    if slots:
        return {s: plain(getattr(v, s)) for s in slots if s[0].islower()}
    raise TypeError(f"cannot make {type(v)!r} plain")


def read_rosbags(path):
    from rosbags.highlevel import AnyReader

    out = {"messages": [], "error": None, "topics": {}}
    with AnyReader([Path(path)]) as reader:
        for conn in reader.connections:
            qos = conn.ext.offered_qos_profiles if hasattr(conn.ext, "offered_qos_profiles") else []
            out["topics"][conn.topic] = {
                "type": conn.msgtype,
                "count": conn.msgcount,
                "qos": [
                    {
                        "history": q.history.value,
                        "depth": q.depth,
                        "reliability": q.reliability.value,
                        "durability": q.durability.value,
                    }
                    for q in qos
                ],
            }
        out["start_time"] = reader.start_time
        out["end_time"] = reader.end_time
        out["message_count"] = reader.message_count
        for conn, timestamp, raw in reader.messages():
            msg = reader.deserialize(raw, conn.msgtype)
            out["messages"].append(
                {"topic": conn.topic, "type": conn.msgtype, "log_time": timestamp, "value": plain(msg)}
            )
    return out


def read_mcap(path, linear):
    from mcap.reader import NonSeekingReader, make_reader
    from mcap_ros2.decoder import DecoderFactory

    out = {"messages": [], "error": None, "topics": {}}
    with open(path, "rb") as f:
        if linear:
            reader = NonSeekingReader(f, decoder_factories=[DecoderFactory()])
        else:
            reader = make_reader(f, decoder_factories=[DecoderFactory()])
        try:
            # In file order: time ordering would load everything before yielding anything.
            for schema, channel, message, decoded in reader.iter_decoded_messages(log_time_order=False):
                out["topics"][channel.topic] = {
                    "type": schema.name,
                    "qos": channel.metadata.get("offered_qos_profiles"),
                }
                out["messages"].append(
                    {
                        "topic": channel.topic,
                        "type": schema.name,
                        "log_time": message.log_time,
                        "value": plain(decoded),
                    }
                )
        except Exception as e:  # an unfinished file ends in an error after its last record
            if not linear:
                raise
            out["error"] = f"{type(e).__name__}: {e}"
    return out


def sample(i):
    """The i-th sample messages of each type, as plain dicts (the writers' ground truth)."""
    stamp = {"sec": 1_700_000_000 + i, "nanosec": (i * 7919) % 1_000_000_000}
    pose = {
        "position": {"x": i * 0.5, "y": -i / 3.0, "z": 1e-300 * i},
        "orientation": {"x": 0.0, "y": 0.0, "z": (i % 7) / 7.0, "w": 1.0},
    }
    return {
        "/chatter": ("std_msgs/msg/String", {"data": f"hello {i} \u00e9"}),
        "/pose": (
            "geometry_msgs/msg/PoseStamped",
            {"header": {"stamp": stamp, "frame_id": "map"}, "pose": pose},
        ),
    }


def write_rosbags(path, version, n, storage):
    from rosbags.interfaces import Qos, QosDurability, QosHistory, QosLiveliness, QosReliability, QosTime
    from rosbags.rosbag2 import StoragePlugin, Writer
    from rosbags.typesys import Stores, get_typestore

    store = get_typestore(Stores.ROS2_HUMBLE)
    inf = QosTime(9223372036, 854775807)
    qos = {
        "/chatter": Qos(QosHistory.KEEP_LAST, 10, QosReliability.RELIABLE, QosDurability.VOLATILE,
                        inf, inf, QosLiveliness.AUTOMATIC, inf, False),
        "/pose": Qos(QosHistory.KEEP_LAST, 5, QosReliability.BEST_EFFORT, QosDurability.VOLATILE,
                     inf, inf, QosLiveliness.AUTOMATIC, inf, False),
    }
    out = {"messages": []}
    plugin = {"mcap": StoragePlugin.MCAP, "sqlite3": StoragePlugin.SQLITE3}[storage]
    with Writer(Path(path), version=version, storage_plugin=plugin) as writer:
        conns = {}
        for topic, (typ, _) in sample(0).items():
            conns[topic] = writer.add_connection(topic, typ, typestore=store, offered_qos_profiles=[qos[topic]])
        for i in range(n):
            for topic, (typ, value) in sample(i).items():
                msg = build(store, typ, value)
                t = 1_700_000_000_000_000_000 + i * 10_000_000
                writer.write(conns[topic], t, store.serialize_cdr(msg, typ))
                out["messages"].append({"topic": topic, "type": typ, "log_time": t, "value": plain(value)})
    return out


def build(store, typ, value):
    """A rosbags message object from a plain dict, recursively by the type's fields."""
    cls = store.types[typ]
    fields = {}
    for f in dataclasses.fields(cls):
        if f.name.startswith("_"):
            continue
        v = value[f.name]
        if isinstance(v, dict):
            sub = store.fielddefs[typ][1]
            subtype = next(d for name, d in sub if name == f.name)[1]
            v = build(store, subtype, v)
        fields[f.name] = v
    return cls(**fields)


def write_mcap(path, n, compression):
    from mcap.writer import CompressionType
    from mcap_ros2.writer import Writer

    defs = {
        "std_msgs/msg/String": "string data\n",
        "geometry_msgs/msg/PoseStamped": POSE_STAMPED_DEF,
    }
    out = {"messages": []}
    with open(path, "wb") as f:
        kind = {"zstd": CompressionType.ZSTD, "lz4": CompressionType.LZ4, "none": CompressionType.NONE}
        writer = Writer(f, chunk_size=8192, compression=kind[compression])
        schemas = {typ: writer.register_msgdef(typ, text) for typ, text in defs.items()}
        for i in range(n):
            for topic, (typ, value) in sample(i).items():
                t = 1_700_000_000_000_000_000 + i * 10_000_000
                writer.write_message(topic, schemas[typ], value, log_time=t, publish_time=t, sequence=i)
                out["messages"].append({"topic": topic, "type": typ, "log_time": t, "value": plain(value)})
        writer.finish()
    return out


SEP = "=" * 80 + "\n"
POSE_STAMPED_DEF = (
    "std_msgs/Header header\nPose pose\n"
    + SEP + "MSG: std_msgs/Header\nbuiltin_interfaces/Time stamp\nstring frame_id\n"
    + SEP + "MSG: builtin_interfaces/Time\nint32 sec\nuint32 nanosec\n"
    + SEP + "MSG: geometry_msgs/Pose\nPoint position\nQuaternion orientation\n"
    + SEP + "MSG: geometry_msgs/Point\nfloat64 x\nfloat64 y\nfloat64 z\n"
    + SEP + "MSG: geometry_msgs/Quaternion\nfloat64 x 0\nfloat64 y 0\nfloat64 z 0\nfloat64 w 1\n"
)


MSGS = Path(__file__).resolve().parent.parent.parent / "msgs" / "reflex_nav_msgs" / "msg"
OBSTACLE_DEF = (
    "std_msgs/Header header\nCircleObstacle[] obstacles\n"
    + SEP + "MSG: std_msgs/Header\nbuiltin_interfaces/Time stamp\nstring frame_id\n"
    + SEP + "MSG: builtin_interfaces/Time\nint32 sec\nuint32 nanosec\n"
    + SEP + "MSG: reflex_nav_msgs/CircleObstacle\ngeometry_msgs/Point center\nfloat64 radius\n"
    + "geometry_msgs/Vector3 velocity\n"
    + SEP + "MSG: geometry_msgs/Point\nfloat64 x\nfloat64 y\nfloat64 z\n"
    + SEP + "MSG: geometry_msgs/Vector3\nfloat64 x\nfloat64 y\nfloat64 z\n"
)


def scene(n):
    """(topic, type, log_time, plain value) of the scene's messages, in time order."""
    t0 = 1_700_000_000_000_000_000
    hdr = lambda t: {"stamp": {"sec": t // 1_000_000_000, "nanosec": t % 1_000_000_000}, "frame_id": "map"}
    pose = lambda x, y: {"position": {"x": x, "y": y, "z": 0.0},
                         "orientation": {"x": 0.0, "y": 0.0, "z": 0.0, "w": 1.0}}
    out = [("/goal_pose", "geometry_msgs/msg/PoseStamped", t0, {"header": hdr(t0), "pose": pose(8.0, 8.0)})]
    obstacles = [
        {"center": {"x": cx, "y": cy, "z": 0.0}, "radius": 0.75, "velocity": {"x": 0.0, "y": 0.0, "z": 0.0}}
        for cx, cy in [(3.0, 6.0), (6.0, 6.0), (6.0, 3.0)]
    ]
    for k in range(1, n + 1):
        t = t0 + k * 100_000_000
        out.append(("/obstacles", "reflex_nav_msgs/msg/CircleObstacleArray", t,
                    {"header": hdr(t), "obstacles": obstacles}))
        out.append(("/pose", "geometry_msgs/msg/PoseStamped", t,
                    {"header": hdr(t), "pose": pose(1.0 + 0.25 * k, 2.0 + 0.125 * k)}))
    return out


def write_scene(kind, path, n):
    msgs = scene(n)
    out = {"messages": [{"topic": a, "type": b, "log_time": t, "value": plain(v)} for a, b, t, v in msgs]}
    if kind == "rosbags":
        from rosbags.rosbag2 import Writer
        from rosbags.typesys import Stores, get_types_from_msg, get_typestore

        store = get_typestore(Stores.ROS2_HUMBLE)
        types = {}
        for name in ["CircleObstacle", "CircleObstacleArray"]:
            types.update(get_types_from_msg((MSGS / f"{name}.msg").read_text(), f"reflex_nav_msgs/msg/{name}"))
        store.register(types)
        with Writer(Path(path), version=8) as writer:
            conns = {}
            for topic, typ, t, value in msgs:
                if topic not in conns:
                    conns[topic] = writer.add_connection(topic, typ, typestore=store)
                writer.write(conns[topic], t, store.serialize_cdr(build_any(store, typ, value), typ))
    else:
        from mcap_ros2.writer import Writer

        defs = {"geometry_msgs/msg/PoseStamped": POSE_STAMPED_DEF,
                "reflex_nav_msgs/msg/CircleObstacleArray": OBSTACLE_DEF}
        with open(path, "wb") as f:
            writer = Writer(f)
            schemas = {typ: writer.register_msgdef(typ, text) for typ, text in defs.items()}
            for i, (topic, typ, t, value) in enumerate(msgs):
                writer.write_message(topic, schemas[typ], value, log_time=t, publish_time=t, sequence=i)
            writer.finish()
    return out


def build_any(store, typ, value):
    """Like build, with sequences of messages too."""
    cls = store.types[typ]
    fields = {}
    defs = dict(store.fielddefs[typ][1])
    for f in dataclasses.fields(cls):
        if f.name.startswith("_"):
            continue
        v = value[f.name]
        d = defs[f.name]
        if isinstance(v, dict):
            v = build_any(store, d[1], v)
        elif isinstance(v, list) and v and isinstance(v[0], dict):
            sub = d[1][0][1]
            v = [build_any(store, sub, x) for x in v]
        fields[f.name] = v
    return cls(**fields)


def main(argv):
    cmd = argv[1]
    if cmd == "read-rosbags":
        out = read_rosbags(argv[2])
    elif cmd == "read-mcap":
        out = read_mcap(argv[2], "--linear" in argv[3:])
    elif cmd == "write-rosbags":
        out = write_rosbags(argv[2], int(argv[3]), int(argv[4]), argv[5] if len(argv) > 5 else "mcap")
    elif cmd == "write-mcap":
        out = write_mcap(argv[2], int(argv[3]), argv[4] if len(argv) > 4 else "zstd")
    elif cmd == "write-scene":
        out = write_scene(argv[2], argv[3], int(argv[4]))
    else:
        raise SystemExit(f"unknown command {cmd}")
    json.dump(out, sys.stdout)


if __name__ == "__main__":
    main(sys.argv)
