#!/usr/bin/env python3
"""Writes the seeds of fuzz/corpus/{mit_motor_codec,hardware_bridge,motor_emulator}/: valid
frames of the MIT protocol (commands, 6- and 8-byte replies, enter/exit/zero) and a few
hostile ones (error frame, RTR, extended id, DLC 15), in each harness's input layout
(see the harness sources). Usage: fuzz/make_can_seeds.py [fuzz/corpus]"""
import os
import struct
import sys

out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "corpus")


def f64(*xs):
    return b"".join(struct.pack(">d", x) for x in xs)


def u32(x):
    return struct.pack(">I", x)


def save(harness, name, data):
    os.makedirs(os.path.join(out, harness), exist_ok=True)
    with open(os.path.join(out, harness, name), "wb") as f:
        f.write(data)


# --- mit_motor_codec: mode, host, flags, id, [error class], length, 8 data, command, motor, reply
def codec_seed(flags, can_id, length, data, error_class=None, mode=0):
    s = bytes([mode, 0, flags]) + u32(can_id)
    if flags & 4:
        s += u32(error_class or 0)
    s += bytes([length]) + bytes(data)
    s += f64(0.5, 1.0, 40.0, 1.0, 0.0) + bytes([1]) + f64(0.2, -0.5, 1.5, 35.0) + bytes([0])
    return s


command = [0x80, 0x00, 0x80, 0x00, 0x51, 0x33, 0x37, 0xFF]
reply8 = [0x01, 0x80, 0x00, 0x7F, 0xF8, 0x00, 0x1E, 0x00]
special = lambda last: [0xFF] * 7 + [last]
save("mit_motor_codec", "command", codec_seed(0, 1, 8, command))
save("mit_motor_codec", "reply8", codec_seed(0, 0, 8, reply8))
save("mit_motor_codec", "reply6", codec_seed(0, 0, 6, reply8[:6] + [0, 0]))
for last, name in ((0xFC, "enter"), (0xFD, "exit"), (0xFE, "zero")):
    save("mit_motor_codec", name, codec_seed(0, 1, 8, special(last)))
save("mit_motor_codec", "error_frame", codec_seed(4, 0, 8, [0] * 8, error_class=0x40))
save("mit_motor_codec", "rtr", codec_seed(2, 0, 8, reply8))
save("mit_motor_codec", "extended", codec_seed(1 | 8, 0x12345678, 8, command))
save("mit_motor_codec", "dlc15", codec_seed(16, 0, 15, reply8))
# mode 3: ranges from the input (the AK80-9's), then the 8-byte status reply
save("mit_motor_codec", "own_ranges",
     bytes([3]) + f64(-12.5, 12.5, -50, 50, 0, 500, 0, 5, -18, 18) + bytes([0]) + codec_seed(0, 1, 8, command)[1:])

# --- hardware_bridge: activate byte, then ops: bus, op, arguments
# joint i (leg i // 3 of L1 L2 L3 R1 R2 R3, joint i % 3) is on bus (i // 3) % 3, motor id
# (i // 9) * 3 + i % 3 + 1 (config/hardware/joint_map.yaml).
def reply_op(i, op=2 | 16 | 32):
    bus = (i // 3) % 3
    return bytes([bus, op, i]) + bytes([0, 0x80, 0x00, 0x7F, 0xF8, 0x00, 30, 0])


def command_op(leg, v=(140, 120, 128), stance=False):
    return bytes([0, 3 | (16 if stance else 0)]) + bytes(v) + u32(7) + bytes([leg])


def cycle_op(ms=10):
    return bytes([0, 4, ms * 2])


walk = bytes([0])
for tick in range(6):
    for i in range(18):
        walk += reply_op(i)
    for leg in range(6):
        walk += command_op(leg, stance=leg % 2 == tick % 2)
    walk += cycle_op()
save("hardware_bridge", "walk", walk)
hostile = bytes([0])
for flags, can_id, length in ((4, 0, 8), (2, 0, 8), (1, 0, 8), (32, 0, 12), (0, 0, 7), (8, 0x7FF, 8)):
    hostile += bytes([1, 0, flags]) + u32(can_id) + u32(0x40) + bytes([length]) + bytes(reply8)
hostile += cycle_op()
save("hardware_bridge", "hostile_frames", walk[:200] + hostile[1:] + walk[200:])
save("hardware_bridge", "estop", walk[:400] + bytes([0, 7 | 16]) + walk[400:] + bytes([0, 7]) + bytes([0, 6, 1]))

# --- motor_emulator: flags, id, length, 8 data, special byte (time steps and faults between)
def emu_frame(flags, can_id, length, data, special_last=None):
    s = bytes([flags]) + u32(can_id) + bytes([length]) + bytes(data)
    s += bytes([1, special_last - 0xFC]) if special_last is not None else bytes([0])
    return s


run = emu_frame(0, 1, 8, [0] * 8, 0xFC) + emu_frame(0, 2, 8, [0] * 8, 0xFC)
for step in range(10):
    run += emu_frame(0, 1, 8, command) + emu_frame(0, 2, 8, command) + bytes([0xC0, 50])
run += emu_frame(0, 1, 8, [0] * 8, 0xFE) + emu_frame(0, 1, 8, [0] * 8, 0xFD)
save("motor_emulator", "run", run)
save("motor_emulator", "hostile", run[:40] + emu_frame(4, 1, 8, command) + emu_frame(2, 1, 8, command) +
     emu_frame(1, 1, 8, command) + emu_frame(32, 1, 12, command) + emu_frame(0, 1, 7, command) +
     bytes([0x80, 0, 1]) + run[40:])
