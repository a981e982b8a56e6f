"""Command line shared by the tree checkers under tests/ (docs references,
include structure, function length): `checker.py ROOT` prints the problems
found (exit 1 if any, 0 if none) and `checker.py --self-test` runs the
checker's planted-error test. Usage errors print the checker's docstring and
exit 2."""
import os


def run(argv, doc, check, self_test, what, ok_message):
    """argv as sys.argv; check(root) -> list of problem lines; what names a
    problem in the count line ("include problem(s)")."""
    if len(argv) == 2 and argv[1] == "--self-test":
        return self_test()
    if len(argv) != 2:
        print(doc)
        return 2
    problems = check(os.path.abspath(argv[1]))
    for p in problems:
        print(p)
    if problems:
        print(f"{len(problems)} {what}")
        return 1
    print(ok_message)
    return 0


def self_test_verdict(expected, got, clean, what, match=lambda want, line: line == want):
    """The end of a checker's self-test: the problems `got` on the tree with
    planted errors must be the `expected` ones (each matched by a line of
    `got`, as many lines as expected) and the clean tree's problems `clean`
    none. Prints the verdict; returns the exit code (0 passed, 1 failed)."""
    missing = [e for e in expected if not any(match(e, line) for line in got)]
    if missing or len(got) != len(expected):
        print("self-test: expected\n  " + "\n  ".join(expected) + "\ngot\n  " + "\n  ".join(got))
        return 1
    if clean:
        print("self-test: a clean tree was reported:\n  " + "\n  ".join(clean))
        return 1
    print(f"self-test: {len(expected)} {what} found, clean tree passes")
    return 0
