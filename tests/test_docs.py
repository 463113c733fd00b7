"""Every citation of a README topic in the code, configs, tests and results resolves to a page or a
section of docs/ (the rule is in README.md, above its table of pages), and every docs/ link in README.md
and docs/ points at a file that exists."""

import re
import subprocess

from conftest import ROOT

CITE = re.compile(r'README "([^"]+)"')
LINK = re.compile(r"\]\((docs/[^)#\s]+|[\w\-]+\.md)(?:#[^)]*)?\)")


def tracked(*suffixes):
    out = subprocess.run(["git", "ls-files"], cwd=ROOT, capture_output=True, text=True, check=True).stdout.split()
    return [ROOT / f for f in out if f.endswith(suffixes) and (ROOT / f).is_file()]


def test_every_readme_citation_names_a_docs_page_or_section():
    readme = (ROOT / "README.md").read_text()
    topics = set(re.findall(r"^\| ([^|]+?) \| \[docs/", readme, re.M))
    headings = [h.strip() for page in (ROOT / "docs").glob("*.md")
                for h in re.findall(r"^#+ (.+)$", page.read_text(), re.M)]
    assert topics and headings
    unresolved = {}
    for path in tracked(".py", ".yaml", ".md", ".xml", ".cfg"):
        if path in (ROOT / "README.md", ROOT / "tests" / "test_docs.py"):    # the rule, and this check
            continue
        for cited in CITE.findall(path.read_text(errors="replace")):
            if cited not in topics and not any(h.startswith(cited) for h in headings):
                unresolved.setdefault(cited, []).append(str(path.relative_to(ROOT)))
    assert not unresolved, unresolved


def test_every_docs_link_points_at_a_file():
    missing = []
    for page in [ROOT / "README.md", *(ROOT / "docs").glob("*.md")]:
        for target in LINK.findall(page.read_text()):
            base = ROOT if target.startswith("docs/") else page.parent
            if not (base / target).is_file():
                missing.append((page.name, target))
    assert not missing, missing
