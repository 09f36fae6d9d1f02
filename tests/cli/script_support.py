"""What the command-line script tests share: a fresh work folder, checks that
are counted and reported at the end, running the CLI, listing files, and a
plain 8-bit gray PNG writer (no imaging library needed)."""
import os
import shutil
import struct
import subprocess
import sys
import zlib

failures = []


def fresh_dir(path):
    shutil.rmtree(path, ignore_errors=True)
    os.makedirs(path)


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what, flush=True)
    if not ok:
        failures.append(what)


def finish(noun="failed"):
    """Exits 1 with a count when a check failed."""
    if failures:
        print(f"{len(failures)} {noun}", file=sys.stderr)
        sys.exit(1)


def run(exe, *args, timeout):
    p = subprocess.run([exe, *args], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, timeout=timeout)
    return p.returncode, p.stdout, p.stderr


def files_under(d):
    out = []
    for root, _, names in os.walk(d):
        out += [os.path.relpath(os.path.join(root, n), d) for n in names]
    return sorted(out)


def write_gray_png(file, rows, width):
    """`rows`: one bytes object of `width` gray levels per image row."""
    data = b"".join(b"\0" + r for r in rows)

    def chunk(kind, payload):
        return struct.pack(">I", len(payload)) + kind + payload + struct.pack(">I", zlib.crc32(kind + payload))

    with open(file, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, len(rows), 8, 0, 0, 0, 0)) +
                chunk(b"IDAT", zlib.compress(data)) + chunk(b"IEND", b""))
