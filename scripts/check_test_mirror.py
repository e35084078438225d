#!/usr/bin/env python3
"""Checks that the tests mirror the code (README.md "Layout"; issue 34 item 7).

    python3 scripts/check_test_mirror.py [ROOT]      (default: this checkout)

Every src/MODULE/[SUB/]FILE.cpp has its tests/MODULE/[SUB/]FILE_test.cpp whose first line says that it tests
it ("// Tests for MODULE/[SUB/]FILE.cpp", with or without "src/"), or an entry in tests/mirror_exempt.txt:
"src/MODULE/FILE.cpp  REASON", one a line (# starts a comment), for a file that is only glue. An entry
needs its reason, must name a src file that exists and that has no mirror test (a file that gets one leaves
the list). A reason that begins "glue:" marks wiring with nothing of its own to test; "pending:" a file with
logic still tested only through others, which wants its own tests (counted in the last line). Prints every
problem, one a line, and exits 1 if there is any; ctest runs it as scripts.check_test_mirror
(tests/scripts/check_test_mirror_test.py).
"""
import os
import sys

EXEMPT = os.path.join("tests", "mirror_exempt.txt")


def read_exemptions(root):
    """{src path: reason} of tests/mirror_exempt.txt, and the problems of its lines."""
    exempt, problems = {}, []
    path = os.path.join(root, EXEMPT)
    if not os.path.exists(path):
        return exempt, problems
    with open(path) as f:
        for number, line in enumerate(f, 1):
            line = line.split("#", 1)[0].strip()
            if not line:
                continue
            parts = line.split(None, 1)
            where = f"{EXEMPT}:{number}"
            if len(parts) < 2:
                problems.append(f"{where}: {parts[0]} has no reason")
            elif parts[0] in exempt:
                problems.append(f"{where}: {parts[0]} is listed twice")
            else:
                exempt[parts[0]] = parts[1]
    return exempt, problems


def sources(root):
    """Every src/**/*.cpp, as paths relative to root with '/', sorted."""
    found = []
    for directory, _, files in os.walk(os.path.join(root, "src")):
        for name in files:
            if name.endswith(".cpp"):
                found.append(os.path.relpath(os.path.join(directory, name), root).replace(os.sep, "/"))
    return sorted(found)


def mirror_of(source):
    """src/MODULE/FILE.cpp -> tests/MODULE/FILE_test.cpp."""
    return "tests/" + source[len("src/"):-len(".cpp")] + "_test.cpp"


def says_it_tests(first_line, source):
    """Whether a test file's first line says it tests `source` (src/MODULE/FILE.cpp)."""
    if not first_line.startswith("// Tests for "):
        return False
    name = source[len("src/"):]
    return any(ref in first_line for ref in (name, "src/" + name))


def problems(root):
    exempt, found = read_exemptions(root)
    srcs = sources(root)
    for source in srcs:
        test = mirror_of(source)
        test_path = os.path.join(root, test)
        if os.path.exists(test_path):
            with open(test_path) as f:
                first = f.readline().rstrip("\n")
            if not says_it_tests(first, source):
                found.append(f"{test}: its first line does not say it tests {source[len('src/'):]}: {first!r}")
            if source in exempt:
                found.append(f"{EXEMPT}: {source} has its test {test}: take it off the list")
        elif source not in exempt:
            found.append(f"{source}: no {test} (or an entry in {EXEMPT}, for a file that is only glue)")
    for source in sorted(set(exempt) - set(srcs)):
        found.append(f"{EXEMPT}: {source} is not a src .cpp file")
    return found


def main(argv):
    root = argv[1] if len(argv) > 1 else os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    found = problems(root)
    for p in found:
        print(p)
    srcs = sources(root)
    exempt, _ = read_exemptions(root)
    mirrored = sum(os.path.exists(os.path.join(root, mirror_of(s))) for s in srcs)
    pending = sum(reason.startswith("pending") for reason in exempt.values())
    print(f"{mirrored} of {len(srcs)} src .cpp files have their mirror test, {len(exempt)} are exempt "
          f"({pending} pending); {len(found)} problem{'' if len(found) == 1 else 's'}", file=sys.stderr)
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
