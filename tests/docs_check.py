#!/usr/bin/python3
"""The documentation's rules, checked cheaply (ctest DocsCheck, label unit):
- README.md has at most 300 lines (the rest belongs in docs/);
- every relative link in README.md and docs/*.md points to a file of the repository, and a link
  to a heading of a markdown file (file.md#anchor, or #anchor) to a heading that exists;
- no development history by issue number: no "issue 12" / "issues 16-17" / "#12" references.

    tests/docs_check.py [--root DIR]      (default: the repository holding this script)

Exit code 0 when every rule holds, 1 naming each violation by file and line, 77 (skipped) in a tree
without README.md (the tests' container leaves the documentation out)."""
import argparse
import glob
import os
import re
import sys

MAX_README_LINES = 300

# [text](target) and <target>-free inline links; images alike. Reference-style links are not used.
LINK = re.compile(r"!?\[(?:[^\]\\]|\\.)*\]\(\s*<?([^)\s>]+)>?(?:\s+\"[^\"]*\")?\s*\)")
# "issue 12", "Issue #12", "issues 16-17", "issues 16–17"; and a bare "#12" not inside a word, a
# path or a URL (a URL's "#L12" anchor starts with a letter and is not matched).
ISSUE_WORD = re.compile(r"\bissues?\s*#?\s*\d+", re.IGNORECASE)
ISSUE_HASH = re.compile(r"(?<![\w/&#])#\d+\b")
FENCE = re.compile(r"^\s*(```|~~~)")


def slug(heading):
    """GitHub's anchor of a heading: lower case, markup and punctuation dropped, spaces to '-'."""
    text = re.sub(r"`([^`]*)`", r"\1", heading.strip())
    text = re.sub(r"\[([^\]]*)\]\([^)]*\)", r"\1", text)
    text = text.lower()
    text = "".join(c for c in text if c.isalnum() or c in " -_")
    return text.replace(" ", "-")


def anchors(path):
    found, counts, in_fence = set(), {}, False
    with open(path, encoding="utf-8") as f:
        for line in f:
            if FENCE.match(line):
                in_fence = not in_fence
                continue
            m = None if in_fence else re.match(r"^#{1,6}\s+(.*?)\s*#*\s*$", line)
            if m:
                base = slug(m.group(1))
                n = counts.get(base, 0)
                counts[base] = n + 1
                found.add(base if n == 0 else f"{base}-{n}")
    return found


def check(root):
    problems = []
    readme = os.path.join(root, "README.md")
    files = [readme] + sorted(glob.glob(os.path.join(root, "docs", "*.md")))
    with open(readme, encoding="utf-8") as f:
        n = sum(1 for _ in f)
    if n > MAX_README_LINES:
        problems.append(f"README.md: {n} lines, at most {MAX_README_LINES} (move the rest to docs/)")
    anchor_cache = {}
    for path in files:
        rel = os.path.relpath(path, root)
        in_fence = False
        with open(path, encoding="utf-8") as f:
            lines = f.read().split("\n")
        for i, line in enumerate(lines, 1):
            if FENCE.match(line):
                in_fence = not in_fence
            for m in list(ISSUE_WORD.finditer(line)) + list(ISSUE_HASH.finditer(line)):
                problems.append(f"{rel}:{i}: an issue reference '{m.group(0)}' (say what the code does, not which issue changed it)")
            if in_fence:
                continue
            for m in LINK.finditer(line):
                target = m.group(1)
                if re.match(r"^[a-z][a-z0-9+.-]*:", target, re.IGNORECASE):  # http:, https:, mailto:
                    continue
                file_part, _, anchor = target.partition("#")
                dest = os.path.normpath(os.path.join(os.path.dirname(path), file_part)) if file_part else path
                if not os.path.abspath(dest).startswith(os.path.abspath(root) + os.sep):
                    problems.append(f"{rel}:{i}: link '{target}' leaves the repository")
                    continue
                if not os.path.exists(dest):
                    problems.append(f"{rel}:{i}: link '{target}': {os.path.relpath(dest, root)} does not exist")
                    continue
                if anchor and dest.endswith(".md") and os.path.isfile(dest):
                    if dest not in anchor_cache:
                        anchor_cache[dest] = anchors(dest)
                    if anchor not in anchor_cache[dest]:
                        problems.append(f"{rel}:{i}: link '{target}': no heading '#{anchor}' in {os.path.relpath(dest, root)}")
    return problems


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--root", default=os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    args = ap.parse_args()
    if not os.path.isfile(os.path.join(args.root, "README.md")):
        # The tests' container leaves the documentation out (.dockerignore: *.md, docs/), so that
        # editing it does not rebuild the image: nothing to check there.
        print(f"docs_check: skipped: no README.md in {args.root} (a tree without its documentation, "
              "e.g. the tests' container)", file=sys.stderr)
        return 77
    problems = check(args.root)
    for p in problems:
        print("docs_check: " + p, file=sys.stderr)
    if problems:
        print(f"docs_check: {len(problems)} problem(s)", file=sys.stderr)
        return 1
    print("docs_check: README.md and docs/*.md: line limit, links and anchors, no issue numbers: ok")
    return 0


if __name__ == "__main__":
    sys.exit(main())
