#!/usr/bin/env python3
"""Checks that the project stands alone and that its manual matches the tree.

1. No tracked file reads a path outside the project: a clone in an empty folder has nothing
   beside it, so a file that names a path climbing out of the tree (the development machines'
   shared folder one level up, `CARGO_MANIFEST_DIR/..`) works there and fails for every user.
2. Every file, script, benchmark, binary, example and test that README.md and docs/*.md name
   exists, so the manual cannot drift from the tree.
3. The manual stays a manual and the code stays readable: README.md at most 300 lines with no
   table cell over 250 characters, docs/validation.md at most 400 lines, every variable
   description of the model descriptions at most 200 characters, and no function in src/ over
   150 lines.

Prints each problem and exits 1 if there is one.
"""
import glob
import re
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
# Spelled in pieces so that this checker does not itself name the paths it looks for.
SHARED = "shared"
OUTSIDE = re.compile(r"\.\./" + SHARED + r"|" + SHARED + r"/reference|CARGO_MANIFEST_DIR\"\)\s*,\s*\"/\.\.")
# Generated at run time (build, demo, study output), not tracked.
GENERATED = ("target/", "out/", ".venv")
TOP = ("src/", "tests/", "scripts/", "examples/", "docs/", "benches/", "modelDescription/", ".ci/")
SUFFIXES = (".py", ".rs", ".toml", ".xml", ".csv", ".png", ".md", ".txt")


def tracked_files():
    out = subprocess.run(["git", "ls-files"], cwd=ROOT, capture_output=True, text=True, check=True)
    return [ROOT / f for f in out.stdout.splitlines()]


def outside_references():
    bad = []
    for path in tracked_files():
        if path.name == "check_tree.py" or not path.is_file():
            continue
        try:
            text = path.read_text(encoding="utf-8")
        except UnicodeDecodeError:
            continue
        for n, line in enumerate(text.splitlines(), 1):
            if OUTSIDE.search(line):
                bad.append(f"{path.relative_to(ROOT)}:{n}: reads outside the project: {line.strip()}")
    return bad


def exists(rel, base=ROOT):
    rel = rel.split("#")[0].rstrip("/.,;:")
    if not rel or rel.startswith(GENERATED) or "<" in rel:
        return True
    target = (base / rel) if not rel.startswith("/") else Path(rel)
    return bool(glob.glob(str(target))) if "*" in rel else target.exists()


def test_names():
    names = set()
    for f in list((ROOT / "tests").rglob("*.py")) + list((ROOT / "tests").rglob("*.rs")) + \
            list((ROOT / "src").rglob("*.rs")):
        names.update(re.findall(r"(?:def|fn)\s+(test_\w+|\w+)\s*\(", f.read_text()))
    return names


def manual_references():
    bad = []
    known_tests = test_names()
    pages = [ROOT / "README.md"] + sorted((ROOT / "docs").glob("*.md"))
    for page in pages:
        text = page.read_text()
        where = page.relative_to(ROOT)
        # Links and images, relative to the page.
        for link in re.findall(r"\]\(([^)\s]+)\)", text):
            if not link.startswith(("http://", "https://", "#")) and not exists(link, page.parent):
                bad.append(f"{where}: link to a missing file: {link}")
        code = re.findall(r"`([^`\n]+)`", text) + re.findall(r"```(?:sh|bash)?\n(.*?)```", text, re.S)
        for span in code:
            for word in re.split(r"[\s(),=]+", span):
                word = word.strip("'\"`").rstrip(".,;:").strip("`")
                if word.startswith(TOP) or (("/" in word) and word.endswith(SUFFIXES)
                                            and not word.startswith(("http", "file:"))):
                    if not exists(word):
                        bad.append(f"{where}: names a missing path: {word}")
            for kind, folder, ext in (("--bench", "benches", ".rs"), ("--bin", "src/bin", ".rs"),
                                      ("--example", "examples", ".rs"), ("--test", "tests", ".rs")):
                for name in re.findall(kind + r"\s+([\w-]+)", span):
                    if not (ROOT / folder / (name + ext)).exists():
                        bad.append(f"{where}: `{kind} {name}`: no {folder}/{name}{ext}")
            if re.fullmatch(r"test_\w+", span) and span not in known_tests:
                bad.append(f"{where}: names a test that does not exist: {span}")
    return bad


README_LINES, CELL, VALIDATION_LINES, DESCRIPTION, FUNCTION_LINES = 300, 250, 400, 200, 150


def sizes():
    bad = []
    readme = (ROOT / "README.md").read_text().splitlines()
    if len(readme) > README_LINES:
        bad.append(f"README.md: {len(readme)} lines, at most {README_LINES}")
    for n, line in enumerate(readme, 1):
        if line.startswith("|"):
            for cell in line.strip().strip("|").split("|"):
                if len(cell.strip()) > CELL:
                    bad.append(f"README.md:{n}: a table cell of {len(cell.strip())} characters, at most {CELL}")
    validation = (ROOT / "docs" / "validation.md").read_text().splitlines()
    if len(validation) > VALIDATION_LINES:
        bad.append(f"docs/validation.md: {len(validation)} lines, at most {VALIDATION_LINES}")
    for xml in sorted((ROOT / "modelDescription").glob("*.xml")):
        for name, text in re.findall(r'<ScalarVariable name="([^"]+)"[^>]*description="([^"]*)"', xml.read_text()):
            # The XML escapes & ' < > " as entities; count them as the one character they are.
            length = len(re.sub(r"&[a-z]+;", "_", text))
            if length > DESCRIPTION:
                bad.append(f"{xml.relative_to(ROOT)}: {name}'s description has {length} characters, "
                           f"at most {DESCRIPTION}")
    for f in sorted((ROOT / "src").rglob("*.rs")):
        for name, start, length in functions(f.read_text()):
            if length > FUNCTION_LINES:
                bad.append(f"{f.relative_to(ROOT)}:{start}: fn {name} has {length} lines, at most {FUNCTION_LINES}")
    return bad


def functions(text):
    """(name, first line, line count) of every fn in Rust source, by brace matching from its
    signature (strings and comments with braces are rare enough in this code to ignore)."""
    lines = text.splitlines()
    out = []
    for n, line in enumerate(lines):
        m = re.match(r"\s*(?:pub(?:\([^)]*\))?\s+)?(?:const\s+)?(?:unsafe\s+)?fn\s+(\w+)", line)
        if not m:
            continue
        depth, opened = 0, False
        for k in range(n, len(lines)):
            code = lines[k].split("//")[0]
            depth += code.count("{") - code.count("}")
            opened = opened or "{" in code
            if opened and depth <= 0:
                out.append((m.group(1), n + 1, k - n + 1))
                break
            if not opened and code.rstrip().endswith(";"):
                break
    return out


def main():
    bad = outside_references() + manual_references() + sizes()
    for b in bad:
        print(b)
    if bad:
        sys.exit(1)
    print("check_tree: nothing reads outside the project; every path the manual names exists; "
          "manual, descriptions and functions within their sizes")


if __name__ == "__main__":
    main()
