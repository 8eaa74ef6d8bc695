#!/usr/bin/env python3
"""ctest for image_report.py's stack bound on a built image: it reads the -fstack-usage files of
the objects the image's map lists, and no others.

usage: image_report_test.py ELF MAP OBJDUMP SIZE

GIVEN the image's own report, WHEN a decoy .su that gives `main` (and a function no image has)
a 60000-byte frame is planted in the build tree beside the image, THEN the report's stack figure
is unchanged (before, every .su under the build tree was read, and another image's or a test
program's `main` lent the image its frame), and the report still cross-checks functions against
.su files of its linked objects. Prints "image_report_test: PASS" on success.
"""
import os
import re
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))


def report(elf, map_path, objdump, size):
    with tempfile.TemporaryDirectory() as d:
        out = os.path.join(d, "report.txt")
        subprocess.run([sys.executable, os.path.join(HERE, "image_report.py"), "--elf", elf, "--objdump", objdump,
                        "--size", size, "--map", map_path, "--flash-budget", "1000000", "--ram-budget", "1000000",
                        "--stack-budget", "1000000", "--out", out], check=True, capture_output=True)
        text = open(out).read()
    stack = int(re.search(r"^stack\s+(\d+)", text, re.M).group(1))
    checked = int(re.search(r"of them (\d+) cross-checked", text).group(1))
    files = int(re.search(r"\((\d+) \.su files of linked objects\)", text).group(1))
    return stack, checked, files


def main():
    if len(sys.argv) != 5:
        sys.stderr.write(__doc__)
        return 2
    elf, map_path, objdump, size = sys.argv[1:]
    stack, checked, files = report(elf, map_path, objdump, size)
    decoy_dir = os.path.join(os.path.dirname(os.path.abspath(elf)), "CMakeFiles", "image_report_decoy.dir")
    os.makedirs(decoy_dir, exist_ok=True)
    decoy = os.path.join(decoy_dir, "decoy.cpp.su")
    try:
        with open(decoy, "w") as f:
            f.write("decoy.cpp:1:5:int main()\t60000\tstatic\n")
        decoyed = report(elf, map_path, objdump, size)
    finally:
        os.remove(decoy)
        os.rmdir(decoy_dir)
    print("image_report_test: stack %d B, %d functions cross-checked with %d .su files; with the decoy %d B" %
          (stack, checked, files, decoyed[0]))
    ok = decoyed == (stack, checked, files) and stack < 60000 and checked > 0 and files > 0
    print("image_report_test: " + ("PASS" if ok else "FAIL"))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
