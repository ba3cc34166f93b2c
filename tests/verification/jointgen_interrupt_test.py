#!/usr/bin/env python3
"""`jointgen import` stopped while it realises joints: by SIGINT (Ctrl-C), and by its parent dying
(a batch killed with SIGKILL, here a shell that started it). Either way it must stop within
seconds and leave nothing: no OUT, no joints folder, no staging folder; SIGINT exits 130 and
says how far it got.

    jointgen_interrupt_test.py JOINTGEN WORK
"""

import os
import pathlib
import shutil
import signal
import subprocess
import sys
import time

BOLTS_PER_ROW = 20  # 400 M6 bolts at medium: seconds of work, so surely still running when stopped


def fail(message):
    print("FAILED: " + message, file=sys.stderr)
    sys.exit(1)


def write_inputs(work):
    """Two overlapping plates (2.5 mm shells, 1 mm sheets 1 mm apart) and a 24 mm grid of bolts."""
    n, h = 200, 2.5
    node = lambda s, i, j: 1 + s * (n + 1) ** 2 + j * (n + 1) + i
    lines = ["*KEYWORD", "*NODE"]
    for s in range(2):
        for j in range(n + 1):
            for i in range(n + 1):
                lines.append(f"{node(s, i, j):8d}{(i + s) * h:16.8g}{(j + s) * h:16.8g}{1.0 * s:16.8g}")
    lines.append("*ELEMENT_SHELL")
    for s in range(2):
        for j in range(n):
            for i in range(n):
                lines.append(f"{1 + s * n * n + j * n + i:8d}{s + 1:8d}{node(s, i, j):8d}{node(s, i + 1, j):8d}"
                             f"{node(s, i + 1, j + 1):8d}{node(s, i, j + 1):8d}")
    lines += ["*PART", "lower plate", "         1         1         1", "*PART", "upper plate", "         2         1         1",
              "*SECTION_SHELL", "         1         2", "       1.0       1.0       1.0       1.0",
              "*MAT_PLASTIC_KINEMATIC", "         1  7.85e-03  210000.0       0.3     200.0   20000.0", "*END"]
    (work / "plates.k").write_text("\n".join(lines) + "\n")
    rows = ["id,type,size,x,y,z"]
    for j in range(BOLTS_PER_ROW):
        for i in range(BOLTS_PER_ROW):
            rows.append(f"{1 + j * BOLTS_PER_ROW + i},bolt,M6,{14 + 24 * i},{14 + 24 * j},0.5")
    (work / "bolts.csv").write_text("\n".join(rows) + "\n")


def wait_for_first_joint(work, process):
    """Until jointgen has realised its first joint (its staging folder holds a file)."""
    staging = work / "out.joints.tmp"
    deadline = time.monotonic() + 60
    while not (staging.is_dir() and any(staging.iterdir())):
        if process.poll() is not None or time.monotonic() > deadline:
            fail(f"jointgen never realised a joint (exit {process.poll()})")
        time.sleep(0.01)


def alive(pid):
    try:
        state = pathlib.Path(f"/proc/{pid}/status").read_text()
    except OSError:
        return False
    return "\nState:\tZ" not in state


def nothing_written(work, how):
    for name in ("out.k", "out.joints", "out.joints.tmp", "out.connections.csv", "out.connections.json"):
        if (work / name).exists():
            fail(f"{how}: {name} was left behind")


def main(jointgen, work):
    work = pathlib.Path(work)
    shutil.rmtree(work, ignore_errors=True)
    work.mkdir(parents=True)
    write_inputs(work)
    command = [jointgen, "import", "plates.k", "bolts.csv", "-o", "out.k", "--resolution", "medium"]

    # SIGINT, as a terminal's Ctrl-C sends it.
    process = subprocess.Popen(command, cwd=work, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    wait_for_first_joint(work, process)
    process.send_signal(signal.SIGINT)
    try:
        _, messages = process.communicate(timeout=30)
    except subprocess.TimeoutExpired:
        process.kill()
        fail("jointgen did not stop within 30 s of SIGINT")
    if process.returncode != 130:
        fail(f"SIGINT: exit {process.returncode}, expected 130:\n{messages}")
    if "interrupted: SIGINT after" not in messages or f"of {BOLTS_PER_ROW ** 2} connections: nothing written" not in messages:
        fail("SIGINT: the message does not say how far it got:\n" + messages)
    nothing_written(work, "SIGINT")

    # Its parent killed outright: a shell that started it (with the variable a batch sets) and waits.
    shell = subprocess.Popen(["bash", "-c", 'export TWOSCALE_PARENT_PID=$$; "$@" & echo $! > jointgen.pid; wait', "bash"] + command,
                             cwd=work, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    wait_for_first_joint(work, shell)
    pid = int((work / "jointgen.pid").read_text())
    shell.kill()
    shell.wait()
    deadline = time.monotonic() + 30
    while alive(pid) and time.monotonic() < deadline:
        time.sleep(0.05)
    if alive(pid):
        os.kill(pid, signal.SIGKILL)
        fail("jointgen outlived its parent killed with SIGKILL by 30 s")
    nothing_written(work, "parent killed")
    print("jointgen interrupt test passed")


if __name__ == "__main__":
    if len(sys.argv) != 3:
        fail("usage: jointgen_interrupt_test.py JOINTGEN WORK")
    main(*sys.argv[1:])
