"""The documentation stays inside the repository.

usage: links_test.py SOURCE_DIR   (ctest Docs.LinksStayInTheRepository)

Fails when a markdown file in docs/ or README.md
- links (`[text](target)`, `![image](target)`, `[label]: target`, `<img src="target">`) to a
  relative path that does not exist in the repository, or to a heading anchor (`file.md#anchor`,
  `#anchor`) that no heading of the target file makes (GitHub's rule: lower case, punctuation
  dropped, spaces to '-');
- links to anything outside the repository: a relative path that climbs out of it
  (`../shared/spec/...`), an absolute path, a file: URL. Web addresses (http, https) and
  mailto: are left alone;
- mentions `shared/` anywhere (the project's private folder beside the repository is not
  part of it: `grep -r "shared/" docs README.md` must find nothing).
Links inside code spans and fenced code blocks are text, not links.
"""
import os
import re
import sys

LINK = re.compile(r"!?\[(?:[^\]\\]|\\.)*\]\(\s*<?([^)\s>]+)>?(?:\s+\"[^\"]*\")?\s*\)")
REFERENCE = re.compile(r"^\s{0,3}\[[^\]]+\]:\s*<?(\S+?)>?(?:\s+.*)?$", re.M)
IMG = re.compile(r"<img\s[^>]*src=\"([^\"]+)\"", re.I)
HEADING = re.compile(r"^#{1,6}\s+(.*?)\s*#*\s*$", re.M)


def without_code(text):
    text = re.sub(r"^(```|~~~).*?^\1[^\n]*$", "", text, flags=re.M | re.S)
    return re.sub(r"`[^`\n]*`", "", text)


def slug(heading):
    heading = re.sub(r"`([^`]*)`", r"\1", heading)
    heading = re.sub(r"\[([^\]]*)\]\([^)]*\)", r"\1", heading)
    heading = heading.strip().lower()
    heading = re.sub(r"[^\w\- ]", "", heading)
    return heading.replace(" ", "-")


def anchors(path):
    with open(path, encoding="utf-8") as f:
        text = re.sub(r"^(```|~~~).*?^\1[^\n]*$", "", f.read(), flags=re.M | re.S)
    seen, out = {}, set()
    for h in HEADING.findall(text):
        s = slug(h)
        n = seen.get(s, 0)
        out.add(s if n == 0 else f"{s}-{n}")
        seen[s] = n + 1
    return out


def check(src, md):
    problems = []
    with open(md, encoding="utf-8") as f:
        raw = f.read()
    rel = os.path.relpath(md, src)
    for n, line in enumerate(raw.splitlines(), 1):
        if "shared/" in line:
            problems.append(f"{rel}:{n}: mentions shared/ (not part of the repository)")
    text = without_code(raw)
    targets = LINK.findall(text) + REFERENCE.findall(text) + IMG.findall(text)
    root = os.path.realpath(src)
    for target in targets:
        if re.match(r"^(https?:|mailto:)", target):
            continue
        if re.match(r"^[a-zA-Z][a-zA-Z0-9+.-]*:", target) or target.startswith("/"):
            problems.append(f"{rel}: link to {target}: outside the repository")
            continue
        path, _, anchor = target.partition("#")
        resolved = os.path.realpath(os.path.join(os.path.dirname(md), path)) if path else os.path.realpath(md)
        if resolved != root and not resolved.startswith(root + os.sep):
            problems.append(f"{rel}: link to {target}: outside the repository")
        elif not os.path.exists(resolved):
            problems.append(f"{rel}: link to {target}: no such file in the repository")
        elif anchor and resolved.endswith(".md") and anchor not in anchors(resolved):
            problems.append(f"{rel}: link to {target}: no heading makes the anchor #{anchor}")
    return problems, len(targets)


def main():
    src = sys.argv[1]
    docs = os.path.join(src, "docs")
    files = [os.path.join(src, "README.md")] + sorted(
        os.path.join(root, n) for root, _, names in os.walk(docs) for n in names if n.endswith(".md"))
    problems, links = [], 0
    for md in files:
        p, n = check(src, md)
        problems += p
        links += n
    for p in problems:
        print("FAIL " + p)
    print(f"{len(files)} markdown files, {links} links, {len(problems)} problems")
    # The check must see links at all: README.md links into docs/.
    if links < 10:
        print("FAIL fewer than 10 links found: the link pattern is broken")
        return 1
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
