#!/usr/bin/env python3
"""Lists the functions of Bullet's float64 libraries that write the
libraries' own process-wide data (.data / .bss, directly or through an
exported variable's GOT slot), from their disassembly (objdump).

usage: python3 scripts/bullet_globals.py [LIB.so ...]   (default: the Debian float64 libraries)

A write in a function-local static guarded by __cxa_guard (thread-safe
initialisation) is marked G; the others are the ones to judge against the
path vinesim runs on several threads (docs/design/reliability.md,
"Threads"). Static functions have no symbol in a stripped library: objdump
names them after the exported symbol before them, so a hit in an unlikely
function (a destructor) is read in the disassembly at the printed address.
"""
import collections
import re
import subprocess
import sys

DEFAULT = ["/usr/lib/x86_64-linux-gnu/lib%s-float64.so.3.24" % n for n in ("LinearMath", "BulletCollision", "BulletDynamics")]
NOT_WRITES = ("cmp", "test", "ucomis", "comis", "push", "lea", "jmp", "call", "nop", "prefetch")


def run(*cmd):
    return subprocess.run(cmd, capture_output=True, text=True, check=True).stdout


def scan(lib):
    ranges = []
    for line in run("objdump", "-h", lib).splitlines():
        f = line.split()
        if len(f) >= 7 and f[1] in (".data", ".bss"):
            ranges.append((f[1], int(f[3], 16), int(f[3], 16) + int(f[2], 16)))
    got = {}  # GOT slot -> writable exported variable
    data = {l.split()[2].split("@")[0] for l in run("nm", "-D", "--defined-only", lib).splitlines()
            if len(l.split()) == 3 and l.split()[1] in "BD"}
    for line in run("objdump", "-R", lib).splitlines():
        f = line.split()
        if len(f) == 3 and f[1] == "R_X86_64_GLOB_DAT" and f[2].split("@")[0] in data:
            got[int(f[0], 16)] = f[2].split("@")[0]
    func, guarded = None, set()
    writes = collections.defaultdict(set)
    for line in run("objdump", "-d", "--no-show-raw-insn", "-C", lib).splitlines():
        m = re.match(r"^[0-9a-f]+ <(.*)>:$", line)
        if m:
            func = m.group(1)
            continue
        if "__cxa_guard_acquire" in line:
            guarded.add(func)
        m = re.search(r"#\s+([0-9a-f]+)", line)
        if "(%rip)" not in line or not m:
            continue
        target = int(m.group(1), 16)
        parts = line.split("\t", 1)[-1].split("#")[0].strip().split(None, 1)
        if len(parts) < 2 or parts[0].startswith(NOT_WRITES):
            continue
        if target in got:  # loads the variable's address: judged by hand
            writes[func].add("address of " + got[target] + " at " + line.split(":")[0].strip())
        elif "(%rip)" in parts[1].split(",")[-1]:
            for name, lo, hi in ranges:
                if lo <= target < hi:
                    writes[func].add("%s+%x" % (name, target - lo))
    print("==", lib)
    for f, targets in sorted(writes.items()):
        print(" G" if f in guarded else " -", f[:120], "->", ", ".join(sorted(targets))[:160])


for lib in sys.argv[1:] or DEFAULT:
    scan(lib)
