#!/usr/bin/python3
"""Copies one process's output to its log file and keeps its last lines in memory, rewriting them
into TAIL_FILE (on tmpfs) as they come, so the launcher can show why a process failed even when the
results disk is full and the log file lost the lines.

Usage: log_tail.py LOG_FILE TAIL_FILE [--echo]   (reads the process's output on stdin)
--echo   also copy the output, as it comes, to stderr (the recorder's progress line)."""
import collections
import os
import sys

KEEP = 20


def main():
    if len(sys.argv) < 3 or sys.argv[1] in ("-h", "--help"):
        print(__doc__.strip())
        return 0 if len(sys.argv) >= 2 else 2
    log_path, tail_path = sys.argv[1], sys.argv[2]
    echo = "--echo" in sys.argv[3:]
    tail = collections.deque(maxlen=KEEP)
    partial = b""
    try:
        log = open(log_path, "ab", buffering=0)
    except OSError as e:
        log = None
        tail.append(f"(cannot open {log_path}: {e.strerror}; this output is kept only here)".encode())
    while True:
        try:
            chunk = os.read(0, 65536)
        except InterruptedError:
            continue
        if not chunk:
            break
        if echo:
            os.write(2, chunk)
        if log is not None:
            try:
                log.write(chunk)
            except OSError as e:
                log = None
                tail.append(f"(writing {log_path} failed: {e.strerror}; the rest is kept only here)".encode())
        lines = (partial + chunk).replace(b"\r", b"\n").split(b"\n")
        partial = lines.pop()
        tail.extend(line for line in lines if line.strip())
        write_tail(tail_path, tail, partial)
    write_tail(tail_path, tail, partial)
    return 0


def write_tail(path, tail, partial):
    text = b"\n".join(list(tail) + ([partial] if partial.strip() else [])) + b"\n"
    tmp = path + ".tmp"
    try:
        with open(tmp, "wb") as f:
            f.write(text)
        os.replace(tmp, path)
    except OSError:
        pass  # the tail is a convenience: never fail the process's output for it


if __name__ == "__main__":
    sys.exit(main())
