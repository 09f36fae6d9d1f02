#!/usr/bin/python3
"""Checks the user documentation: README.md at most 250 lines, every
docs/*.md at most 400, and no line of them holding a commit hash (7 or more
hex digits with at least one digit and one letter), an issue number
("issue 7", "issue #7"), a time of day ("17:40", "17:40:05") or a path
outside the repository ("../"). Prints one line per finding and exits 1 if
there is any.

Usage: scripts/check_docs.py [REPO_ROOT]   (default: this script's repository)
"""
import pathlib
import re
import sys

README_MAX = 250
DOC_MAX = 400

# A hex run of 7+ characters standing alone, with a digit and a letter a-f
# (so neither "1234567" nor "deadbeef"-free words like "facade" match).
HASH = re.compile(r"(?<![0-9A-Za-z_])(?=[0-9a-f]*[0-9])(?=[0-9a-f]*[a-f])[0-9a-f]{7,40}(?![0-9A-Za-z_])")
# "issue 7", "issue #7", "issues 7 and 8", "issues 7, 8 and 9" (not the verb:
# "the core issues 2 loads per cycle").
ISSUE = re.compile(r"\bissue\s*#?\d+|\bissues\s*#?\d+(?:\s*,\s*#?\d+)*,?\s+and\s+#?\d+", re.IGNORECASE)
# hh:mm or hh:mm:ss with a two-digit hour (so that a view range such as
# -80:20:80 or 0:20:40 is not taken for one).
TIME = re.compile(r"(?<![\d:.])(?:[01]\d|2[0-3]):[0-5]\d(?::[0-5]\d)?(?![\d:])")
PARENT = re.compile(r"\.\./")


def findings(path: pathlib.Path, max_lines: int, root: pathlib.Path):
    rel = path.relative_to(root)
    lines = path.read_text(encoding="utf-8").splitlines()
    if len(lines) > max_lines:
        yield f"{rel}: {len(lines)} lines, at most {max_lines} allowed"
    for number, line in enumerate(lines, 1):
        for what, pattern in PATTERNS:
            match = pattern.search(line)
            if match:
                yield f"{rel}:{number}: {what} ({match.group(0)!r})"


PATTERNS = (("a commit hash", HASH), ("an issue number", ISSUE),
            ("a time of day", TIME), ("a path outside the repository", PARENT))


def self_test() -> list[str]:
    """The patterns catch what they are for and leave ordinary prose alone."""
    bad = {"measured at 1e6b4df": HASH, "at commit d74e67bc0ffee": HASH, "as issue 9 asks": ISSUE,
           "Issue #12": ISSUE, "cites issues 7, 8 and 9": ISSUE, "took 3 min at 17:40": TIME, "between 09:08:05 and": TIME,
           "see ../shared/paper": PARENT}
    good = ["--views=-80:20:80 and --views=0:20:40", "21,600 frames in 4.9 s", "a facade, decade, added",
            "5/5/10 split, ratio 3:1", "RMS 0.309 ± 0.026", "sha of 1234567 executions", "data/hand/right.glb",
            "this core issues 2 vpmaddwd per cycle"]
    errors = []
    for text, pattern in bad.items():
        if not pattern.search(text):
            errors.append(f"self-test: {pattern.pattern!r} misses {text!r}")
    for text in good:
        for what, pattern in PATTERNS:
            if pattern.search(text):
                errors.append(f"self-test: {text!r} taken for {what}")
    return errors


def main() -> int:
    errors = self_test()
    if errors:
        print("\n".join(errors))
        return 1
    root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else pathlib.Path(__file__).resolve().parent.parent)
    readme = root / "README.md"
    docs = sorted((root / "docs").glob("*.md"))
    if not readme.is_file():
        print(f"check_docs: {readme} does not exist")
        return 1
    problems = list(findings(readme, README_MAX, root))
    for doc in docs:
        problems += findings(doc, DOC_MAX, root)
    for p in problems:
        print(p)
    print(f"check_docs: README.md and {len(docs)} files in docs/: "
          + (f"{len(problems)} problems" if problems else "clean"))
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
