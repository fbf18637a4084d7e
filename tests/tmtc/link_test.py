#!/usr/bin/env python3
"""The TCP side of the tools, against tiny servers written here: artss-tcsend delivers the same
bytes it prints with --hex (whose CRC this script recomputes independently), and artss-tmdump
--connect decodes a stream a server sends.
   link_test.py TCSEND TMDUMP STREAM_FILE"""
import socket
import subprocess
import sys
import threading

tcsend, tmdump, stream = sys.argv[1:4]


def crc16_ccitt_false(data):
    crc = 0xFFFF
    for byte in data:
        crc ^= byte << 8
        for _ in range(8):
            crc = ((crc << 1) ^ 0x1021) if crc & 0x8000 else crc << 1
            crc &= 0xFFFF
    return crc


def listen():
    s = socket.socket()
    s.bind(("127.0.0.1", 0))
    s.listen(1)
    return s, s.getsockname()[1]


# The packet by hand: APID 16 TC with secondary header, sequence flags 11, count 5, length 12,
# PUS 2/8/1 from source 1, opcode 0x0012 (TM_MODE), data 1 (DWELL).
body = bytes.fromhex("1810C005000C2008010001" "0012" "00000001")
want = body + crc16_ccitt_false(body).to_bytes(2, "big")
out = subprocess.run([tcsend, "--hex", "--seq", "5", "TM_MODE", "DWELL"], check=True,
                     capture_output=True, text=True).stdout.strip()
assert out == want.hex().upper(), f"--hex gave {out}, expected {want.hex().upper()}"

srv, port = listen()
got = bytearray()


def accept():
    c, _ = srv.accept()
    while True:
        b = c.recv(100)
        if not b:
            break
        got.extend(b)
    c.close()


t = threading.Thread(target=accept)
t.start()
subprocess.run([tcsend, "--to", f"127.0.0.1:{port}", "--seq", "5", "TM_MODE", "DWELL"],
               check=True)
t.join(10)
assert bytes(got) == want, f"received {bytes(got).hex()}"

srv2, port2 = listen()
data = open(stream, "rb").read()


def serve():
    c, _ = srv2.accept()
    # In pieces that cut packets, as TCP may.
    for k in range(0, len(data), 1000):
        c.sendall(data[k:k + 1000])
    c.close()


t = threading.Thread(target=serve)
t.start()
r = subprocess.run([tmdump, "--connect", f"127.0.0.1:{port2}", "--quiet"], capture_output=True,
                   text=True)
t.join(10)
assert r.returncode == 0, r.stdout + r.stderr
assert "60 packets (60 frames, 0 dwell), 2 complete major frames, 0 bad, 0 gaps" in r.stdout, r.stdout
print("tcsend and tmdump over TCP: all checks passed")
