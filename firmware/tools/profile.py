#!/usr/bin/env python3
"""Where the instructions of an f32 VE step go, statement by statement.

Runs the `profile` image (3 000 VE steps of the paper's case, each through a non-inlined
`step_once`) under QEMU with one instruction per translation block and `-d exec`, so every
executed instruction is logged with its address, and charges each instruction executed inside
`step_once` to the statement of `Generator::step` or of its stages (`run_stages`) it belongs to: its own source line, or the
line of the call it is under (inclusive: the diode solve, the cycle tracker, memcpy, libm).
Addresses are mapped to source lines, inlined frames included, by llvm-symbolizer (Debian's
`llvm` package; rustup's llvm-tools has none), and disassembled by llvm-objdump (llvm-tools).

    cargo build --release --bin profile        # in firmware/
    python3 tools/profile.py                   # in firmware/; ~20 s
    python3 tools/profile.py --lines           # each instruction to its innermost source line

Counts are instructions (not cycles), averaged per step; their total comes within ~1 % of the
`budget` image's VE average (which covers all 201 000 steps, not the first 3 000). With
`--lines` every instruction is charged to the innermost source line it was generated from
(inlined code included, the standard library's operators charged to the line that uses them,
out-of-line calls to their own lines): the view for reading one stage's arithmetic line by
line.
"""
import collections
import os
import re
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
FIRMWARE = os.path.dirname(HERE)
REPO = os.path.dirname(FIRMWARE)
ELF = os.path.join(FIRMWARE, "target", "thumbv7em-none-eabihf", "release", "profile")


def llvm_tool(name):
    sysroot = subprocess.run(["rustc", "--print", "sysroot"], capture_output=True, text=True,
                             check=True).stdout.strip()
    for d in os.listdir(os.path.join(sysroot, "lib", "rustlib")):
        path = os.path.join(sysroot, "lib", "rustlib", d, "bin", name)
        if os.path.exists(path):
            return path
    return name


def disassemble(elf):
    """Addresses of bl/blx instructions (-> length) and the address range of step_once."""
    dis = subprocess.run([llvm_tool("llvm-objdump"), "-d", "--no-show-raw-insn", elf],
                         capture_output=True, text=True, check=True).stdout
    calls, funcs = {}, []
    for line in dis.splitlines():
        m = re.match(r"^([0-9a-f]{8}) <(.*)>:$", line)
        if m:
            funcs.append((int(m.group(1), 16), m.group(2)))
            continue
        m = re.match(r"^\s+([0-9a-f]+):\s+(\S+)", line)
        if m and m.group(2) in ("bl", "blx"):
            # bl is 4 bytes; blx with a register operand 2.
            calls[int(m.group(1), 16)] = 4 if m.group(2) == "bl" else 2
    funcs.sort()
    for i, (addr, name) in enumerate(funcs):
        if "step_once" in name:
            return calls, addr, funcs[i + 1][0]
    sys.exit("no step_once in " + elf)


def trace(elf):
    """Executed instruction addresses, from QEMU's exec log on stdout."""
    cmd = ["timeout", "300", "qemu-system-arm", "-machine", "mps2-an386", "-cpu", "cortex-m4",
           "-nographic", "-semihosting-config", "enable=on,target=native",
           "-accel", "tcg,one-insn-per-tb=on", "-d", "exec,nochain", "-D", "/dev/stdout",
           "-kernel", elf]
    with subprocess.Popen(cmd, stdout=subprocess.PIPE, stdin=subprocess.DEVNULL, text=True,
                          bufsize=1 << 20) as qemu:
        for line in qemu.stdout:  # read to the end: QEMU must never see a closed pipe
            if line.startswith("Trace"):
                yield int(line.split()[3][1:].split("/")[1], 16)
        if qemu.wait() != 0:
            sys.exit("QEMU failed")


def charge(elf, by_pc=False):
    """Instructions per charged address: the step's own address or the call it is under, or
    (`by_pc`) every executed address itself."""
    calls, lo, hi = disassemble(elf)
    charged = collections.Counter()
    steps = 0
    inside, stack, site, prev = False, [], None, None
    for pc in trace(elf):
        if not inside:
            if pc == lo:
                inside, stack, site = True, [], pc
                steps += 1
                charged[site] += 1
            prev = pc
            continue
        if prev in calls and pc != prev + calls[prev]:
            stack.append(prev + calls[prev])
        elif stack and pc == stack[-1]:
            stack.pop()
        in_step = lo <= pc < hi
        if not stack and not in_step:
            inside = False  # step_once returned
        else:
            if not stack:
                site = pc
            charged[pc if by_pc else site] += 1
        prev = pc
    return charged, steps


def symbolize(elf, addrs):
    out = subprocess.run(["llvm-symbolizer", "--inlining", "--functions=linkage", "--demangle",
                          "-e", elf], input="".join(f"{a:#x}\n" for a in addrs),
                         capture_output=True, text=True, check=True).stdout
    blocks = out.strip("\n").split("\n\n")
    assert len(blocks) == len(addrs)
    for addr, block in zip(addrs, blocks):
        lines = block.split("\n")
        yield addr, [(lines[i], lines[i + 1]) for i in range(0, len(lines) - 1, 2)]


def source_line(loc):
    path, _, rest = loc.partition(":")
    line = rest.split(":")[0]
    try:
        with open(path) as f:
            return f.read().splitlines()[int(line) - 1].strip()
    except (OSError, ValueError, IndexError):
        return ""


def main():
    args = [a for a in sys.argv[1:] if a != "--lines"]
    lines = len(args) < len(sys.argv) - 1
    elf = args[0] if args else ELF
    charged, steps = charge(elf, by_pc=lines)
    total = sum(charged.values())
    by_stmt = collections.Counter()
    for addr, frames in symbolize(elf, sorted(charged)):
        key = None
        if lines:
            # The innermost frame outside the standard library (operators, comparisons).
            own = [loc for _, loc in frames if not loc.startswith("/rustc/")] or [frames[0][1]]
            by_stmt[own[0].rsplit(":", 1)[0]] += charged[addr]
            continue
        for fn, loc in frames:  # innermost first
            # A statement of the stages (run_stages), else one of step itself.
            if re.search(r"(CycleTracker.*::update|Partial.*::add)(::h[0-9a-f]+)?$", fn) or re.search(r"Generator.*::(account|node_update|run_stages|step)(::h[0-9a-f]+)?$", fn):
                key = loc.rsplit(":", 1)[0]
                break
        if key is None:
            key = "(outside Generator::step) " + re.sub(r"::h[0-9a-f]{16}$", "", frames[-1][0])
        by_stmt[key] += charged[addr]
    print(f"{steps} steps, {total / steps:.1f} instructions per step under step_once")
    print("per step  statement of Generator::step (calls included)")
    for key, n in by_stmt.most_common():
        if n / steps < 0.5:
            continue
        where = key.replace(REPO + "/", "")
        print(f"{n / steps:8.1f}  {where:32} {source_line(key)[:70]}")


if __name__ == "__main__":
    main()
