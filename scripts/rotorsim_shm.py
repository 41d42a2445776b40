#!/usr/bin/env python3
"""Instructor console for rotorsim's <shared_memory> adapter (docs/adapters.md): reads the published
variables and writes the ones the simulation reads, with the types the layout declares.
Standard library only (mmap, struct); Linux, where POSIX shared memory lives under /dev/shm.

  rotorsim_shm.py [--name /rotorsim] list                   every variable: name, type, direction, value
  rotorsim_shm.py get ROTOR_SPEED MALF_TIPLOSS [--json]     values (a consistent copy of one frame)
  rotorsim_shm.py set MALF_TIPLOSS=1 COLLECTIVE=0.6         write variables the simulation reads
  rotorsim_shm.py wait 'TIPLOSS_APPLIED>=1' --timeout 5     until a condition holds (exit 1 on timeout)
  rotorsim_shm.py                                           interactive: list, get NAME, set NAME=VALUE, quit

Exit codes: 0 done, 1 a timeout or the segment missing, 2 a bad request (unknown variable, wrong
type, writing a published variable).
"""
import argparse
import json
import math
import mmap
import os
import struct
import sys
import time

MAGIC = b"RSHM"
VERSION = 1
HEADER = struct.Struct("=4sIIIQQdII16x")  # magic version count entrySize seq frame time pid state
ENTRY = struct.Struct("=40sIIQQ")          # name type direction value(8 bytes) wseq
TYPES = {1: "f64", 2: "i32", 3: "bool"}
DIRECTIONS = {1: "published", 2: "read"}
STATES = {1: "running", 2: "finished"}


class Usage(Exception):
    pass


class Segment:
    def __init__(self, name, wait_s=0.0):
        path = "/dev/shm/" + name.lstrip("/")
        deadline = time.monotonic() + wait_s
        while True:
            try:
                fd = os.open(path, os.O_RDWR)
                try:
                    self.m = mmap.mmap(fd, 0)
                finally:
                    os.close(fd)
                if len(self.m) >= HEADER.size and self.m[0:4] == MAGIC:
                    break
                self.m.close()
            except (FileNotFoundError, ValueError):
                pass
            if time.monotonic() >= deadline:
                raise FileNotFoundError("no rotorsim shared memory '%s' (is the simulation running?)" % name)
            time.sleep(0.01)
        magic, version, count, size, *_ = HEADER.unpack_from(self.m, 0)
        if version != VERSION or size != ENTRY.size:
            raise Usage("layout version %d, entry size %d: this tool reads version %d" % (version, size, VERSION))
        self.vars = {}
        for i in range(count):
            name, typ, direction, _, _ = ENTRY.unpack_from(self.m, HEADER.size + ENTRY.size * i)
            self.vars[name.rstrip(b"\0").decode()] = (i, TYPES[typ], DIRECTIONS[direction])

    def offset(self, i):
        return HEADER.size + ENTRY.size * i

    def decode(self, typ, raw):
        if typ == "f64":
            return struct.unpack("=d", raw)[0]
        if typ == "i32":
            return struct.unpack("=i4x", raw)[0]
        return bool(struct.unpack("=I4x", raw)[0])

    def snapshot(self):
        """One consistent copy: header and every value of the same frame (the seqlock)."""
        while True:
            seq0 = struct.unpack_from("=Q", self.m, 16)[0]
            data = bytes(self.m[:HEADER.size + ENTRY.size * len(self.vars)])
            seq1 = struct.unpack_from("=Q", self.m, 16)[0]
            if seq0 == seq1 and seq0 % 2 == 0:
                break
            time.sleep(0.0005)
        _, _, _, _, _, frame, t, pid, state = HEADER.unpack_from(data, 0)
        values = {}
        for name, (i, typ, _) in self.vars.items():
            o = self.offset(i) + 48
            values[name] = self.decode(typ, data[o:o + 8])
        return {"frame": frame, "time_s": t, "pid": pid, "state": STATES.get(state, "?"), "values": values}

    def encode(self, name, text):
        if name not in self.vars:
            raise Usage("unknown variable '%s' (list shows them)" % name)
        i, typ, direction = self.vars[name]
        if direction != "read":
            raise Usage("%s is published by the simulation, not read: it cannot be written" % name)
        if typ == "f64":
            try:
                v = float(text)
            except ValueError:
                raise Usage("%s is f64: '%s' is not a number" % (name, text))
            if not math.isfinite(v):
                raise Usage("%s is f64: '%s' is not finite" % (name, text))
            return i, struct.pack("=d", v)
        if typ == "i32":
            try:
                v = int(text, 0)
            except ValueError:
                raise Usage("%s is i32: '%s' is not an integer" % (name, text))
            if not -2**31 <= v < 2**31:
                raise Usage("%s is i32: %d is out of range" % (name, v))
            return i, struct.pack("=i4x", v)
        table = {"0": 0, "1": 1, "false": 0, "true": 1, "off": 0, "on": 1}
        if text.lower() not in table:
            raise Usage("%s is bool: '%s' is not 0, 1, true, false, on or off" % (name, text))
        return i, struct.pack("=I4x", table[text.lower()])

    def write(self, assignments):
        """Check every NAME=VALUE first, then write each under its write sequence."""
        writes = []
        for a in assignments:
            if "=" not in a:
                raise Usage("'%s': expected NAME=VALUE" % a)
            name, text = a.split("=", 1)
            writes.append(self.encode(name, text))
        snap = self.snapshot()
        for i, raw in writes:
            o = self.offset(i)
            wseq = struct.unpack_from("=Q", self.m, o + 56)[0]
            struct.pack_into("=Q", self.m, o + 56, wseq + 1)  # odd: being written
            self.m[o + 48:o + 56] = raw                        # one aligned 8-byte copy
            struct.pack_into("=Q", self.m, o + 56, wseq + 2)
        after = self.snapshot()
        return snap["frame"], snap["time_s"], after["frame"], after["time_s"]


def parse_condition(text):
    for op in (">=", "<=", "==", "!=", ">", "<"):
        if op in text:
            name, value = text.split(op, 1)
            return name, op, float(value)
    raise Usage("'%s': expected NAME>=VALUE (or <=, ==, !=, >, <)" % text)


def holds(v, op, x):
    v = float(v)
    return {">=": v >= x, "<=": v <= x, "==": v == x, "!=": v != x, ">": v > x, "<": v < x}[op]


def show(seg, names, as_json):
    snap = seg.snapshot()
    for n in names:
        if n not in seg.vars:
            raise Usage("unknown variable '%s' (list shows them)" % n)
    if as_json:
        if names:
            snap["values"] = {n: snap["values"][n] for n in names}
        print(json.dumps(snap))
        return
    for n in names or seg.vars:
        i, typ, direction = seg.vars[n]
        print("%-24s %-4s %-9s %s" % (n, typ, direction, snap["values"][n]))


def wait(seg, condition, timeout):
    name, op, x = parse_condition(condition)
    if name not in seg.vars:
        raise Usage("unknown variable '%s' (list shows them)" % name)
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        snap = seg.snapshot()
        if holds(snap["values"][name], op, x):
            print(json.dumps({"frame": snap["frame"], "time_s": snap["time_s"], name: snap["values"][name]}))
            return 0
        time.sleep(0.002)
    print("timeout: %s not reached in %g s" % (condition, timeout), file=sys.stderr)
    return 1


def interactive(seg):
    print("rotorsim shared memory: list | get NAME... | set NAME=VALUE... | quit")
    for line in sys.stdin:
        words = line.split()
        if not words:
            continue
        try:
            if words[0] in ("quit", "exit"):
                break
            elif words[0] == "list":
                show(seg, [], False)
            elif words[0] == "get":
                show(seg, words[1:], False)
            elif words[0] == "set":
                print("written after frame %d (t = %.4f s)" % seg.write(words[1:])[:2])
            else:
                print("error: unknown command '%s'" % words[0])
        except Usage as e:
            print("error: %s" % e)
        sys.stdout.flush()
    return 0


def main():
    ap = argparse.ArgumentParser(description="read and write rotorsim's shared memory (docs/adapters.md)")
    ap.add_argument("--name", default="/rotorsim", help="the <shared_memory name> (default /rotorsim)")
    ap.add_argument("--wait-open", type=float, default=0.0, metavar="S", help="wait up to S seconds for the segment")
    ap.add_argument("--json", action="store_true", help="get: one JSON object (frame, time_s, pid, state, values)")
    ap.add_argument("--timeout", type=float, default=5.0, help="wait: give up after this many seconds (default 5)")
    ap.add_argument("command", nargs="?", choices=["list", "get", "set", "wait"])
    ap.add_argument("args", nargs="*")
    a = ap.parse_args()
    try:
        seg = Segment(a.name, a.wait_open)
        if a.command is None:
            return interactive(seg)
        if a.command in ("list", "get"):
            show(seg, a.args if a.command == "get" else [], a.json)
            return 0
        if a.command == "set":
            if not a.args:
                raise Usage("set: expected NAME=VALUE ...")
            frame, t, frame_after, t_after = seg.write(a.args)
            if a.json:  # the frames published just before and just after the write
                print(json.dumps({"written_after_frame": frame, "time_s": t, "frame_after": frame_after, "time_after_s": t_after}))
            else:
                print("written after frame %d (t = %.4f s)" % (frame, t))
            return 0
        if len(a.args) != 1:
            raise Usage("wait: expected one condition, e.g. 'ROTOR_SPEED>=27'")
        return wait(seg, a.args[0], a.timeout)
    except FileNotFoundError as e:
        print("rotorsim_shm: %s" % e, file=sys.stderr)
        return 1
    except Usage as e:
        print("rotorsim_shm: error: %s" % e, file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
