"""Blocks of a Markdown file that a script writes from stored results.

A block is

    <!-- BEGIN generated:NAME -->
    ...
    <!-- END generated:NAME -->

and everything between the two marker lines belongs to the script that owns
the file: it is replaced on every run, never edited by hand. A writer calls

    generated_blocks.main({path: {NAME: text, ...}, ...}, sys.argv[1:])

which rewrites the blocks of each file, or with --check leaves the files as
they are, prints how each differs from what would be written and returns 1
(scripts/check_generated_docs.sh). A block in a file that the writer does
not write, or a block it writes that the file lacks, is an error: so a
number cannot stay behind in a block nobody writes any more. Standard
library only.
"""
import difflib
import os
import re
import sys

BLOCK = re.compile(r"^(?P<indent>[ \t]*)<!-- BEGIN generated:(?P<name>[A-Za-z0-9_.-]+) -->\n"
                   r"(?P<body>.*?)"
                   r"^(?P=indent)<!-- END generated:(?P=name) -->$", re.S | re.M)
MARKER = re.compile(r"<!-- (BEGIN|END) generated:([A-Za-z0-9_.-]+) -->")


class BlockError(RuntimeError):
    pass


def substitute(text, blocks, path="file"):
    """text with the body of every block NAME replaced by blocks[NAME]."""
    found = [m.group("name") for m in BLOCK.finditer(text)]
    markers = [m.group(2) for m in MARKER.finditer(text)]
    if len(markers) != 2 * len(found):
        raise BlockError("%s: unpaired or nested generated-block markers (%s)" % (path, ", ".join(markers)))
    duplicates = sorted({n for n in found if found.count(n) > 1})
    unknown = sorted(set(found) - set(blocks))
    missing = sorted(set(blocks) - set(found))
    if duplicates or unknown or missing:
        raise BlockError("%s: %s" % (path, "; ".join(
            part for part in (
                duplicates and "blocks named twice: " + ", ".join(duplicates),
                unknown and "blocks no writer writes: " + ", ".join(unknown),
                missing and "blocks missing from the file: " + ", ".join(missing)) if part)))

    def body(m):
        indent = m.group("indent")
        lines = blocks[m.group("name")].rstrip("\n").split("\n")
        inner = "".join((indent + line if line else "") + "\n" for line in lines)
        return "%s<!-- BEGIN generated:%s -->\n%s%s<!-- END generated:%s -->" % (
            indent, m.group("name"), inner, indent, m.group("name"))
    return BLOCK.sub(body, text)


def main(files, argv, root=None):
    """files: {path relative to root: {block name: text}}. Returns the exit status."""
    check = "--check" in argv
    root = root or os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    status = 0
    for rel, blocks in files.items():
        path = os.path.join(root, rel)
        with open(path, encoding="utf-8") as f:
            old = f.read()
        try:
            new = substitute(old, blocks, rel)
        except BlockError as e:
            print("generated blocks: %s" % e, file=sys.stderr)
            status = 1
            continue
        if new == old:
            print("%s: generated blocks up to date" % rel)
            continue
        if check:
            print("%s differs from what its writer writes from the stored results:" % rel)
            sys.stdout.writelines(difflib.unified_diff(
                old.splitlines(True), new.splitlines(True), "a/" + rel, "b/" + rel, n=1))
            status = 1
        else:
            with open(path, "w", encoding="utf-8") as f:
                f.write(new)
            print("%s: generated blocks written" % rel)
    return status


def fmt_range(values, digits, sep="-"):
    """'lo-hi' of values at the given decimals ('x' if they round equal)."""
    lo, hi = "%.*f" % (digits, min(values)), "%.*f" % (digits, max(values))
    return lo if lo == hi else lo + sep + hi


def md_tables(text):
    """The Markdown tables in a text: lists of rows, each a dict keyed by the header."""
    def cells(line):
        return [c.strip().replace("\\|", "|") for c in re.split(r"(?<!\\)\|", line.strip().strip("|"))]
    tables, lines = [], text.splitlines()
    i = 0
    while i < len(lines):
        if lines[i].startswith("|") and i + 1 < len(lines) and lines[i + 1].startswith("|---"):
            head = cells(lines[i])
            rows, i = [], i + 2
            while i < len(lines) and lines[i].startswith("|"):
                rows.append(dict(zip(head, cells(lines[i]))))
                i += 1
            tables.append(rows)
        else:
            i += 1
    return tables
