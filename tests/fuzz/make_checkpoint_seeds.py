#!/usr/bin/env python3
"""Writes the fuzz_checkpoint seeds (tests/fuzz/corpus/checkpoint/): small checkpoints in the
format of io/checkpoint_file.hpp and design/state_archive.hpp, with a valid checksum."""
import os
import struct

M64 = (1 << 64) - 1


class Checksum:  # state::Checksum
    def __init__(self):
        self.h, self.pending, self.fill, self.total = 0x243F6A8885A308D3, 0, 0, 0

    def mix(self, w):
        self.h ^= (w * 0x87c37b91114253d5) & M64
        self.h = ((((self.h << 31) | (self.h >> 33)) & M64) * 0x4cf5ad432745937f + 0x52dce729) & M64

    def add(self, data):
        for b in data:  # byte by byte: the value is the same for any split
            self.total += 1
            self.pending |= b << (8 * self.fill)
            self.fill += 1
            if self.fill == 8:
                self.mix(self.pending)
                self.pending, self.fill = 0, 0

    def value(self):
        h = self.h ^ ((self.pending * 0x9E3779B97F4A7C15) & M64)
        h ^= self.total
        h ^= h >> 33
        h = (h * 0xff51afd7ed558ccd) & M64
        return h ^ (h >> 33)


def record(name, type_code, size, values):
    n = name.encode()
    count = len(values) // size if size else 0
    return struct.pack("<H", len(n)) + n + struct.pack("<BIQ", type_code, size, count) + values


def text(name, s):
    return record(name, 4, 1, s.encode())


def u64(name, v):
    return record(name, 3, 8, struct.pack("<Q", v))


def i64(name, v):
    return record(name, 2, 8, struct.pack("<q", v))


def f64(name, *v):
    return record(name, 1, 8, struct.pack("<%dd" % len(v), *v))


def envelope(payload, version=1):
    s = Checksum()
    s.add(payload)
    return (b"FRACOPT CKPT\r\n\x1a\n" + struct.pack("<IIQ", version, 0, len(payload)) + payload +
            struct.pack("<Q", s.value()))


identity = (text("identity.design_name", "fuzz") + u64("identity.design_hash", 1) +
            text("identity.fidelity", "screening") + u64("identity.seed", 1) +
            i64("identity.threads", 1) + f64("time_s", 0.05))
body = (f64("run.dem.dt", 1.7e-6) + f64("run.dem.particles.column1", 0.001, 0.002, 0.003) +
        record("run.dem.coupling", 5, 1, b"\x01") + u64("run.result.diagnostics.size", 2) +
        text("run.result.diagnostics[0]", "adhesion on") + text("run.result.diagnostics[1]", "") +
        record("run.observer.results.file", 0, 1, b"\x89HDF\r\n\x1a\n" + bytes(24)))
here = os.path.join(os.path.dirname(os.path.abspath(__file__)), "corpus", "checkpoint")
os.makedirs(here, exist_ok=True)
seeds = {
    "identity-only.ckpt": envelope(identity),
    "records.ckpt": envelope(identity + body),
    "other-design.ckpt": envelope(identity.replace(b"fuzz", b"other") + body),
    "version-2.ckpt": envelope(identity, version=2),
}
for name, data in seeds.items():
    with open(os.path.join(here, name), "wb") as f:
        f.write(data)
