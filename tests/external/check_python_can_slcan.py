"""python-can's slcan interface on one end of a pty pair, hilbench's SLCAN transport (through
hil_link_echo, as the adapter) on the other: frames go both ways and come back intact.
Usage: /usr/bin/python3 check_python_can_slcan.py PTY COUNT"""
import sys

import can

path, count = sys.argv[1], int(sys.argv[2])
bus = can.Bus(interface="slcan", channel=path, bitrate=1000000, sleep_after_open=0)
errors = 0
try:
    for i in range(count):
        ext = i % 2 == 1
        arb = (0x1ABC0000 + i) if ext else (0x100 + i) % 0x7FF
        msg = can.Message(arbitration_id=arb, is_extended_id=ext, data=bytes((i * 3 + k) % 256 for k in range(i % 9)))
        bus.send(msg)
        back = bus.recv(timeout=3.0)
        want = (arb + 1) & (0x1FFFFFFF if ext else 0x7FF)
        if back is None:
            print(f"frame {i}: no echo", file=sys.stderr)
            errors += 1
            break
        if back.arbitration_id != want or back.is_extended_id != ext or bytes(back.data) != bytes(msg.data):
            print(f"frame {i}: sent {msg}, got {back}", file=sys.stderr)
            errors += 1
finally:
    bus.shutdown()
print(f"python-can {can.__version__} slcan: {count} frames each way, {errors} errors")
sys.exit(1 if errors else 0)
