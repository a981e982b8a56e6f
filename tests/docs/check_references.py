#!/usr/bin/env python3
"""Keep the model documentation in the repository and its references valid.

    check_references.py <source dir>     check the tracked files of a checkout
    check_references.py --self-test      check that each rule catches its error

Rules, over every tracked or new, not ignored, text file (git ls-files; a plain
walk when the tree is not a git checkout):
  1. no file cites design notes kept outside the repository (their upper-case
     name followed by a section sign, or their file name): the model is
     documented in docs/model/;
  2. every docs/model/<page>.md named anywhere exists, and its #anchor, if
     given, is a heading of that page;
  3. every relative markdown link [text](target) in a .md file points to an
     existing file (and, for a .md target with #anchor, to one of its headings).
Exit status 0 when clean, 1 with one line per problem (file:line: what).
"""
import os
import re
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tools"))
import checker_cli  # noqa: E402

# Built from pieces so that this file does not match its own rule.
OUTSIDE_NAME = "DES" + "IGN"
OUTSIDE_NOTES = re.compile(OUTSIDE_NAME + r"(\s*§|\.md)")
MODEL_PAGE = re.compile(r"docs/model/([A-Za-z0-9_.-]+\.md)(#[A-Za-z0-9_-]+)?")
MD_LINK = re.compile(r"\[[^\]]*\]\(([^)\s]+)\)")
TEXT_SUFFIXES = (".md", ".hpp", ".cpp", ".h", ".py", ".pyi", ".yaml", ".yml", ".txt", ".sh", ".cmake",
                 ".toml", ".cfg", ".in")
SKIP_DIRS = {".git", "build", ".venv", "__pycache__"}


def tracked_files(root):
    try:
        out = subprocess.run(["git", "-C", root, "ls-files", "-z", "--cached", "--others", "--exclude-standard"], check=True, capture_output=True).stdout
        files = [f for f in out.decode().split("\0") if f]
        if files:
            return files
    except (OSError, subprocess.CalledProcessError):
        pass
    files = []
    for d, dirs, names in os.walk(root):
        dirs[:] = [x for x in dirs if x not in SKIP_DIRS and not x.startswith("build")]
        for n in names:
            files.append(os.path.relpath(os.path.join(d, n), root))
    return files


def is_text(path):
    base = os.path.basename(path)
    return path.endswith(TEXT_SUFFIXES) or base in ("CMakeLists.txt", "README", "run")


def slug(heading):
    """GitHub's anchor of a markdown heading."""
    s = heading.strip().lower()
    s = re.sub(r"[^\w\- ]", "", s)
    return s.replace(" ", "-")


def anchors(path, cache):
    if path not in cache:
        found = set()
        in_code = False
        counts = {}
        with open(path, encoding="utf-8") as f:
            for line in f:
                if line.lstrip().startswith("```"):
                    in_code = not in_code
                    continue
                m = re.match(r"#{1,6}\s+(.*?)\s*#*\s*$", line)
                if m and not in_code:
                    a = slug(m.group(1))
                    n = counts.get(a, 0)
                    counts[a] = n + 1
                    found.add(a if n == 0 else f"{a}-{n}")
        cache[path] = found
    return cache[path]


def check(root):
    problems = []
    cache = {}
    for rel in sorted(tracked_files(root)):
        path = os.path.join(root, rel)
        if not is_text(rel) or not os.path.isfile(path) or os.path.samefile(path, __file__):
            continue  # (this file plants errors for its self-test)
        try:
            with open(path, encoding="utf-8") as f:
                lines = f.readlines()
        except UnicodeDecodeError:
            continue
        in_code = False
        for no, line in enumerate(lines, 1):
            where = f"{rel}:{no}"
            if OUTSIDE_NOTES.search(line):
                problems.append(f"{where}: cites design notes outside the repository; "
                                f"point to the page of docs/model/ instead")
            for m in MODEL_PAGE.finditer(line):
                page = os.path.join(root, "docs", "model", m.group(1))
                if not os.path.isfile(page):
                    problems.append(f"{where}: docs/model/{m.group(1)} does not exist")
                elif m.group(2) and m.group(2)[1:] not in anchors(page, cache):
                    problems.append(f"{where}: docs/model/{m.group(1)} has no heading for {m.group(2)}")
            if not rel.endswith(".md"):
                continue
            if line.lstrip().startswith("```"):
                in_code = not in_code
            if in_code:
                continue
            for m in MD_LINK.finditer(line):
                target = m.group(1)
                if re.match(r"[a-z][a-z0-9+.-]*:", target):  # http:, https:, mailto:, ...
                    continue
                file_part, _, anchor = target.partition("#")
                dest = os.path.normpath(os.path.join(os.path.dirname(path), file_part)) if file_part else path
                if not os.path.exists(dest):
                    problems.append(f"{where}: link target {target} does not exist")
                elif anchor and dest.endswith(".md") and anchor not in anchors(dest, cache):
                    problems.append(f"{where}: link target {target}: no heading for #{anchor}")
    return problems


def self_test():
    """Each rule must catch its error on a small tree, and a clean tree must pass."""
    with tempfile.TemporaryDirectory() as root:
        os.makedirs(os.path.join(root, "docs", "model"))
        os.makedirs(os.path.join(root, "src"))

        def write(rel, text):
            with open(os.path.join(root, rel), "w", encoding="utf-8") as f:
                f.write(text)

        write("docs/model/loads.md", "# Loads\n\n## The paper profile\n\nSee [layout](layout.md).\n")
        write("docs/model/layout.md", "# Layout\n\nBack to [loads](loads.md#the-paper-profile).\n")
        write("src/a.cpp", "// Profiles: docs/model/loads.md#the-paper-profile\n")
        clean = check(root)
        write("src/b.cpp", "// see " + OUTSIDE_NAME + " §6\n")
        write("src/c.hpp", "// model: docs/model/missing.md\n")
        write("src/d.hpp", "// docs/model/loads.md#no-such-heading\n")
        write("docs/model/thermal.md", "# Thermal\n\n[gone](../nowhere.md) [bad anchor](loads.md#nope)\n")
        got = check(root)
    expected = ["src/b.cpp:1: cites", "src/c.hpp:1: docs/model/missing.md",
                "src/d.hpp:1: docs/model/loads.md has no heading", "docs/model/thermal.md:3: link target ../nowhere.md",
                "docs/model/thermal.md:3: link target loads.md#nope"]
    return checker_cli.self_test_verdict(expected, got, clean, "planted errors",
                                         match=lambda want, line: line.startswith(want))

if __name__ == "__main__":
    sys.exit(checker_cli.run(sys.argv, __doc__, check, self_test, "documentation reference problem(s)",
                           "documentation references: ok"))
