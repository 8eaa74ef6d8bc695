#!/usr/bin/env python3
"""Size and worst-case stack of a Cortex-M image, checked against budgets.

Flash = every allocated section in flash plus the .data load image; static RAM = .data +
.bss and any other allocated RAM/CCM section except the reserved .stack.

Worst-case stack, summed along the call graph of the linked image:
  * frame of each function = what its prologue reserves, read from the disassembly
    (push/stmdb = 4 bytes per register, vpush = 4 per S / 8 per D register,
    sub sp = the immediate), cross-checked with the compiler's -fstack-usage (.su) figure
    where the .su names the same function; the larger of the two is used. Only the .su files
    of the objects the linker map says went into this image are read: the build tree also
    holds other images and the on-target test programs, whose own `main` (or any function of
    the same name) would otherwise lend this image its frame.
  * edges = bl/blx to a function, and tail calls (b/b.w to another function's start).
  * thread worst = deepest path from Reset_Handler; interrupt worst = deepest path from any
    vector-table handler + 108 bytes (the FPU exception frame of 26 words, plus 4 of
    alignment), plus one fault level (HardFault on top of a handler: its path + 108).
    All IRQs share one priority level (board_config.hpp), so handlers do not nest.
Unsound cases fail the check instead of passing silently: recursion, indirect calls
(blx rN, and bx rN other than a return) and dynamic stack adjustment (sub sp, rN) are
reported as errors. An image that calls through an interface (the PIL image's FirmwareApp
on hal::CanBus) names every implementation it links with --indirect-callees: each function
with an indirect call then gets an edge to every function whose name contains one of them.
Exit status 1 when a budget is exceeded or the stack cannot be bounded.
"""
import argparse
import collections
import glob
import os
import re
import struct
import subprocess
import sys
import tempfile

FUNC_RE = re.compile(r"^([0-9a-f]+) <(.+)>:$")
INSN_RE = re.compile(r"^\s+([0-9a-f]+):\s+(\S+)\s*(.*)$")
CALL_RE = re.compile(r"^([0-9a-f]+) <([^>+]+)>")
EXCEPTION_FRAME = 108


def run(cmd):
    return subprocess.run(cmd, check=True, capture_output=True, text=True).stdout


def reg_count(reglist):
    n = 0
    for part in reglist.strip("{} ").split(","):
        part = part.strip()
        if not part:
            continue
        m = re.match(r"([rsd])(\d+)-[rsd](\d+)$", part)
        width = 8 if part.startswith("d") else 4
        if m:
            n += (int(m.group(3)) - int(m.group(2)) + 1) * width
        else:
            n += width
    return n


def parse_imm(text):
    m = re.search(r"#(-?(?:0x[0-9a-f]+|\d+))", text)
    return int(m.group(1), 0) if m else None


def disassemble(objdump, elf):
    funcs = collections.OrderedDict()  # name -> dict(addr, frame, calls, problems)
    cur = None
    for line in run([objdump, "-d", "--no-show-raw-insn", elf]).splitlines():
        m = FUNC_RE.match(line)
        if m:
            cur = {"addr": int(m.group(1), 16), "frame": 0, "calls": set(), "tails": [],
                   "problems": [], "indirect": False}
            funcs[m.group(2)] = cur
            name = m.group(2)
            continue
        m = INSN_RE.match(line)
        if not m or cur is None:
            continue
        op, args = m.group(2), m.group(3).split(";")[0].split("@")[0].strip()
        if op in ("push", "push.w") or (op.startswith("stmdb") and args.startswith("sp!")):
            cur["frame"] += reg_count(args[args.index("{"):])
        elif op.startswith("vpush") or (op.startswith("vstmdb") and args.startswith("sp!")):
            cur["frame"] += reg_count(args[args.index("{"):])
        elif op.startswith("sub") and re.match(r"sp,\s*(sp,\s*)?#", args):
            cur["frame"] += parse_imm(args) or 0
        elif op.startswith("sub") and re.match(r"sp,\s*(sp,\s*)?r", args):
            cur["problems"].append("dynamic stack adjustment")
        elif op in ("bl", "blx") or op in ("b", "b.w", "b.n"):
            t = CALL_RE.match(args)
            if t and t.group(2) != name:
                if op.startswith("bl"):
                    cur["calls"].add(t.group(2))
                else:
                    cur["tails"].append((t.group(2), int(t.group(1), 16)))
            elif op == "blx" and args.startswith("r"):
                cur["indirect"] = True
        elif op in ("bx", "bx.n") and args.startswith("r"):
            cur["indirect"] = True  # a tail call through a pointer (bx lr is a return)
    # A branch to the first instruction of another function is a tail call.
    for f in funcs.values():
        for callee, addr in f.pop("tails"):
            if callee in funcs and funcs[callee]["addr"] == addr:
                f["calls"].add(callee)
    return funcs


def qualified_name(signature):
    """'virtual R ns::C::f(args) const' -> 'ns::C::f' (overloads share a key: max is kept)."""
    head, depth, tokens, tok = signature.split("(")[0], 0, [], ""
    for ch in head:
        depth += ch == "<"
        depth -= ch == ">"
        if ch == " " and depth == 0:
            tokens.append(tok)
            tok = ""
        else:
            tok += ch
    return tok or (tokens[-1] if tokens else head)


MAP_OBJECT_RE = re.compile(r"(\S+\.a)\(([^()\s]+\.o(?:bj)?)\)|(\S+\.o(?:bj)?)$")


def linked_su_files(map_path):
    """The .su file of every object the map lists as linked: a direct object's sits beside it
    (x.cpp.obj -> x.cpp.su); an archive member's under the archive's CMake object directory
    (dir/libNAME.a(x.cpp.obj) -> dir/CMakeFiles/NAME.dir/**/x.cpp.su). Objects without one
    (newlib, libgcc) are skipped: the disassembly alone sizes their frames."""
    base = os.path.dirname(os.path.abspath(map_path))
    objects = set()
    with open(map_path) as f:
        for line in f:
            m = MAP_OBJECT_RE.search(line.rstrip("\n"))
            if m:
                objects.add((m.group(1), m.group(2)) if m.group(1) else (None, m.group(3)))
    files = set()
    for archive, obj in objects:
        stem = os.path.splitext(obj)[0] + ".su"
        if archive is None:
            path = os.path.join(base, stem)
            if os.path.exists(path):
                files.add(os.path.normpath(path))
            continue
        lib = os.path.basename(archive)
        if not (lib.startswith("lib") and lib.endswith(".a")):
            continue
        obj_dir = os.path.join(base, os.path.dirname(archive), "CMakeFiles", lib[3:-2] + ".dir")
        files.update(os.path.normpath(p) for p in glob.glob(os.path.join(obj_dir, "**", stem), recursive=True))
    return sorted(files)


def su_frames(paths):
    frames = {}
    for path in paths:
        with open(path) as f:
            for line in f:
                parts = line.rstrip("\n").split("\t")
                if len(parts) < 3:
                    continue
                key = qualified_name(parts[0].split(":", 3)[-1])
                frames[key] = max(frames.get(key, 0), int(parts[1]))
    return frames


def demangled(names, cxxfilt):
    proc = subprocess.run([cxxfilt], input="\n".join(names), capture_output=True, text=True)
    return dict(zip(names, proc.stdout.splitlines())) if proc.returncode == 0 else {}


def vector_handlers(objcopy, elf, funcs):
    with tempfile.TemporaryDirectory() as d:
        out = os.path.join(d, "v.bin")
        subprocess.run([objcopy, "-O", "binary", "--only-section=.isr_vector", elf, out], check=True)
        data = open(out, "rb").read()
    by_addr = {v["addr"]: k for k, v in funcs.items()}
    words = struct.unpack("<%dI" % (len(data) // 4), data)
    return [by_addr.get(w & ~1) for w in words[1:]]  # word 0 is the initial stack pointer


def init_array(prefix, elf, funcs):
    syms = {}
    for line in run([prefix + "nm", elf]).splitlines():
        parts = line.split()
        if len(parts) == 3 and parts[2] in ("__init_array_start", "__init_array_end"):
            syms[parts[2]] = int(parts[0], 16)
    by_addr = {v["addr"]: k for k, v in funcs.items()}
    start, end = syms.get("__init_array_start", 0), syms.get("__init_array_end", 0)
    out = set()
    for line in run([prefix + "objdump", "-s", "-j", ".text", "--start-address=%d" % start,
                     "--stop-address=%d" % end, elf]).splitlines() if end > start else []:
        m = re.match(r"^ ([0-9a-f]{8}) ((?:[0-9a-f]{8} ?){1,4})", line)
        if m:
            for word in m.group(2).split():
                out.add(by_addr.get(struct.unpack("<I", bytes.fromhex(word))[0] & ~1, "?ctor"))
    return out


def deepest(funcs, root, errors, memo, stack):
    if root in memo:
        return memo[root]
    if root in stack:
        errors.append("recursion through %s" % root)
        return 0, [root]
    f = funcs.get(root)
    if f is None:
        errors.append("call to unknown function %s" % root)
        return 0, [root]
    for p in f["problems"]:
        errors.append("%s in %s" % (p, root))
    stack.add(root)
    best = (0, [])
    for callee in sorted(f["calls"]):
        depth, path = deepest(funcs, callee, errors, memo, stack)
        if depth > best[0]:
            best = (depth, path)
    stack.discard(root)
    memo[root] = (f["frame"] + best[0], [root] + best[1])
    return memo[root]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--elf", required=True)
    ap.add_argument("--objdump", default="arm-none-eabi-objdump")
    ap.add_argument("--size", default="arm-none-eabi-size")
    ap.add_argument("--map", required=True, help="the image's linker map: its objects' .su files are read")
    ap.add_argument("--flash-budget", type=int, required=True)
    ap.add_argument("--ram-budget", type=int, required=True)
    ap.add_argument("--stack-budget", type=int, required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--indirect-callees", default="",
                    help="comma-separated name parts: every possible target of the image's indirect calls")
    a = ap.parse_args()
    tool_prefix = a.objdump[: -len("objdump")]

    flash = ram = stack_reserved = 0
    rows = []
    for line in run([a.size, "-A", a.elf]).splitlines():
        parts = line.split()
        if len(parts) != 3 or not parts[1].isdigit():
            continue
        name, size, addr = parts[0], int(parts[1]), int(parts[2])
        in_flash = 0x08000000 <= addr < 0x08100000
        in_ram = 0x20000000 <= addr < 0x20030000 or 0x10000000 <= addr < 0x10010000
        if name == ".stack":
            stack_reserved = size
        elif in_flash:
            flash += size
        elif in_ram:
            ram += size
            if name == ".data":
                flash += size
        else:
            continue
        rows.append("  %-14s %8d  0x%08x" % (name, size, addr))

    funcs = disassemble(a.objdump, a.elf)
    su_files = linked_su_files(a.map)
    su = su_frames(su_files)
    names = demangled(list(funcs), tool_prefix + "c++filt")
    su_used = 0
    for raw, f in funcs.items():
        key = qualified_name(names.get(raw, raw))
        if key in su:
            f["frame"] = max(f["frame"], su[key])
            su_used += 1
    # Indirect calls allowed: Reset_Handler running the static constructors, and calls whose
    # every possible target the caller named (--indirect-callees).
    parts = [p for p in a.indirect_callees.split(",") if p]
    targets = {raw for raw in funcs if any(p in names.get(raw, raw) for p in parts)}
    for raw, f in funcs.items():
        if f["indirect"] and raw == "Reset_Handler":
            f["calls"].update(init_array(tool_prefix, a.elf, funcs))
        elif f["indirect"] and targets:
            f["calls"].update(targets - {raw})
        elif f["indirect"]:
            f["problems"].append("indirect call")

    errors = []
    memo = {}
    thread, thread_path = deepest(funcs, "Reset_Handler", errors, memo, set())
    handlers = [h for h in vector_handlers(tool_prefix + "objcopy", a.elf, funcs) if h]
    isr_best, isr_path = 0, []
    for h in sorted(set(handlers) - {"Reset_Handler"}):
        depth, path = deepest(funcs, h, errors, memo, set())
        if depth > isr_best:
            isr_best, isr_path = depth, path
    fault, _ = deepest(funcs, "HardFault_Handler", errors, memo, set()) if "HardFault_Handler" in funcs else (0, [])
    worst = thread + isr_best + EXCEPTION_FRAME + fault + EXCEPTION_FRAME

    def show(path):
        return " -> ".join(names.get(p, p).split("(")[0] for p in path[:12]) + (" ..." if len(path) > 12 else "")

    lines = ["image   %s" % a.elf, "sections (bytes, address):"] + rows + [
        "flash        %7d / %7d bytes (%.1f KiB)" % (flash, a.flash_budget, flash / 1024),
        "static RAM   %7d / %7d bytes (%.1f KiB)" % (ram, a.ram_budget, ram / 1024),
        "stack        %7d / %7d bytes worst case (reserved %d)" % (worst, a.stack_budget, stack_reserved),
        "  thread     %7d  %s" % (thread, show(thread_path)),
        "  interrupt  %7d  %s (+%d frame)" % (isr_best, show(isr_path), EXCEPTION_FRAME),
        "  fault      %7d  HardFault on top (+%d frame)" % (fault, EXCEPTION_FRAME),
        "  functions %d, of them %d cross-checked with -fstack-usage (%d .su files of linked objects); "
        "max .su frame %d" % (len(funcs), su_used, len(su_files), max(su.values()) if su else 0),
    ]
    failed = []
    if flash > a.flash_budget:
        failed.append("flash over budget")
    if ram > a.ram_budget:
        failed.append("static RAM over budget")
    if worst > a.stack_budget or (stack_reserved and worst > stack_reserved):
        failed.append("stack over budget or over the reserved stack")
    for e in sorted(set(errors)):
        failed.append("stack unbounded: " + e)
    lines += ["FAIL: " + f for f in failed] or ["OK: within budgets"]
    text = "\n".join(lines) + "\n"
    with open(a.out, "w") as f:
        f.write(text)
    sys.stdout.write(text)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
