#!/usr/bin/python3
"""docs/results.md is a copy of the results.md that `grasptune reproduce`
writes into its output folder; this checks that the copy is what the code
writes.

  check_results_page.py DOC PAGE            DOC must equal PAGE byte for byte
                                            (after `make reproduce`: PAGE is out/results.md)
  check_results_page.py DOC PAGE --static   only the parts that do not depend on
                                            the run's options and figures: the
                                            introduction, the methods, the
                                            departures and the measures

The CTest test results_page runs the second form on the small reproduce of the
test suite, so a change of what the page says that is not copied into
docs/results.md (or a hand edit there) fails `make test`; the first form is for
CI after a full `make reproduce`. Exits 1 with the first differing line.
"""
import sys


def static_parts(text):
    """The introduction (up to "## How it was run") and the text from
    "## Methods" up to "## Figures"."""
    intro, _, rest = text.partition("\n## How it was run\n")
    _, _, rest = rest.partition("\n## Methods\n")
    fixed, _, _ = rest.partition("\n## Figures\n")
    return intro + "\n## Methods\n" + fixed


def first_difference(a, b):
    la, lb = a.splitlines(), b.splitlines()
    for i, (x, y) in enumerate(zip(la, lb)):
        if x != y:
            return f"line {i + 1}:\n  committed: {x}\n  written:   {y}"
    return f"the committed text has {len(la)} lines, the written one {len(lb)}"


def main(argv):
    if len(argv) not in (3, 4) or (len(argv) == 4 and argv[3] != "--static"):
        sys.exit(__doc__)
    doc, page = (open(p, encoding="utf-8").read() for p in argv[1:3])
    if len(argv) == 4:
        if "\n## Methods\n" not in page or "\n## Figures\n" not in page:
            sys.exit(f"check_results_page: {argv[2]} is not a results page (no Methods or Figures section)")
        doc, page = static_parts(doc), static_parts(page)
    if doc != page:
        sys.exit(f"check_results_page: {argv[1]} is not what reproduce writes ({argv[2]}); "
                 f"{first_difference(doc, page)}\n(copy the results.md of `make reproduce`)")
    print(f"check_results_page: {argv[1]} matches {argv[2]}{' (the parts that do not depend on the run)' if len(argv) == 4 else ''}")


if __name__ == "__main__":
    main(sys.argv)
