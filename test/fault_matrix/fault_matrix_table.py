#!/usr/bin/env python3
"""The fault matrix's table from its rows' outcomes: each row's test writes one table row to
RESULTS/<id>.md; this puts them in order under the header and checks that the document's table
is that table. On a difference it writes the fresh table to FRESH, which
scripts/refresh-doc-tables.py puts into the document."""
import argparse
import os
import sys

HEADER = ("| row | injected | expected | seen | cause shown | no goal outside the limits or "
          "beyond the step guard | goal after it = hold | log: every tick, contiguous |\n"
          "|---|---|---|---|---|---|---|---|\n")


def table(results):
    rows = sorted(f for f in os.listdir(results) if f.endswith(".md")) if os.path.isdir(results) else []
    body = ""
    for name in rows:
        with open(os.path.join(results, name), encoding="utf-8") as f:
            body += f.read()
    return HEADER + body


def documented(doc):
    with open(doc, encoding="utf-8") as f:
        lines = f.read().splitlines(keepends=True)
    first = HEADER.splitlines(keepends=True)[0]
    if first not in lines:
        return ""
    start = lines.index(first)
    end = start
    while end < len(lines) and lines[end].startswith("|"):
        end += 1
    return "".join(lines[start:end])


def main():
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--results", required=True)
    p.add_argument("--doc", required=True)
    p.add_argument("--fresh", required=True)
    a = p.parse_args()
    fresh = table(a.results)
    if documented(a.doc) == fresh:
        if os.path.exists(a.fresh):
            os.remove(a.fresh)
        return 0
    with open(a.fresh, "w", encoding="utf-8") as f:
        f.write(fresh)
    print(f"{a.doc}: the table differs from the rows' outcomes; the fresh table is {a.fresh} "
          "(scripts/refresh-doc-tables.py puts it in)", file=sys.stderr)
    return 1


if __name__ == "__main__":
    sys.exit(main())
