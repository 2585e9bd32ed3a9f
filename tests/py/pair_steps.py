"""Pairs the step commands of a recorded bag with those of its replay, independently of
reflex-nav: each bag is read with the mcap library (log-time order), every message on a
topic ending in `step` (not under /recorded) is decoded with mcap-ros2-support, and steps
are paired by the header stamp (the pose they answer) and order among equal stamps; a pair
is identical when its CDR bytes are equal. Prints JSON: counts and the unpaired/different
steps."""
import glob
import json
import os
import sys

from mcap.reader import make_reader
from mcap_ros2.decoder import DecoderFactory


def steps(bag):
    files = [bag] if bag.endswith(".mcap") else sorted(glob.glob(os.path.join(bag, "*.mcap")))
    out = []
    for f in files:
        with open(f, "rb") as fh:
            r = make_reader(fh, decoder_factories=[DecoderFactory()])
            for _, ch, msg, dec in r.iter_decoded_messages(log_time_order=True):
                if ch.topic.startswith("/recorded") or not ch.topic.endswith("/step"):
                    continue
                key = (dec.header.stamp.sec, dec.header.stamp.nanosec)
                out.append((key, bytes(msg.data), int(dec.mode), dec.reason))
    return out


def main():
    recorded, new = steps(sys.argv[1]), steps(sys.argv[2])
    by_key = {}
    for k, data, mode, reason in new:
        by_key.setdefault(k, []).append(data)
    used = {}
    paired = identical = 0
    unpaired, different = [], []
    for k, data, mode, reason in recorded:
        n = used.get(k, 0)
        cands = by_key.get(k, [])
        if n >= len(cands):
            unpaired.append({"stamp": list(k), "mode": mode, "reason": reason})
            continue
        used[k] = n + 1
        paired += 1
        if cands[n] == data:
            identical += 1
        else:
            different.append({"stamp": list(k), "mode": mode, "reason": reason})
    json.dump({"recorded": len(recorded), "new": len(new), "paired": paired,
               "identical": identical, "unpaired": unpaired, "different": different,
               "first": {"mode": recorded[0][2], "reason": recorded[0][3]} if recorded else None,
               "last": {"mode": recorded[-1][2], "reason": recorded[-1][3]} if recorded else None},
              sys.stdout)
    sys.stdout.write("\n")


if __name__ == "__main__":
    main()
