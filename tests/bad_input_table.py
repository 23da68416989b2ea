#!/usr/bin/python3
"""Writes the bad-input table of tests/README.md from the test definitions.

    /usr/bin/python3 tests/bad_input_table.py           rewrite the table
    /usr/bin/python3 tests/bad_input_table.py --check   exit 1 if it is out of date

The deck tests are read from tests/fix/lbdem_tests.cmake and the files it
includes: every lbdem_deck_test() / lbdem_bad_mpi_deck_test() call (name,
success or failure, patterns). A row of the table comes from a line

    #: <test> | <bad input or fault> | <keyword or command> [| not by name]

in those files. Every failure test and every test that expects a WARNING
must have one; the outcome follows from the test: failure -> refused,
success with a WARNING pattern -> warned, success without -> accepted on
purpose. The refusals that tests/test_lbdem_options.cpp checks at the
option parser (expect_option_error, expect_error) are matched to the deck
test whose patterns hold the same message fragments (numbers aside); a case
that no deck test shows gets a row of its own.
"""
import difflib
import pathlib
import re
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
README = ROOT / "tests" / "README.md"
FIRST_CMAKE = ROOT / "tests" / "fix" / "lbdem_tests.cmake"
OPTIONS_TEST = ROOT / "tests" / "test_lbdem_options.cpp"
BEGIN = "<!-- bad-input-table: written by tests/bad_input_table.py from the test definitions; do not edit -->"
END = "<!-- bad-input-table end -->"
DECK_FUNCTIONS = {"lbdem_deck_test": 1, "lbdem_bad_mpi_deck_test": 2}  # name -> index of the deck argument
OUTCOMES = ["refused", "refused, not by name", "warned", "accepted on purpose"]


class TableError(Exception):
    pass


# --- CMake ------------------------------------------------------------------

def cmake_unescape(text):
    """The value of a quoted CMake argument's text (escape sequences resolved)."""
    out, i = [], 0
    while i < len(text):
        c = text[i]
        if c == "\\" and i + 1 < len(text):
            n = text[i + 1]
            out.append({"n": "\n", "t": "\t", "r": "\r", ";": "\\;"}.get(n, n))
            i += 2
        else:
            out.append(c)
            i += 1
    return "".join(out)


def cmake_commands(text):
    """(command name, [arguments], line) for every command of a CMake file."""
    commands, i, line, n = [], 0, 1, len(text)
    word = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")
    while i < n:
        c = text[i]
        if c == "\n":
            line += 1
            i += 1
        elif c.isspace():
            i += 1
        elif c == "#":
            while i < n and text[i] != "\n":
                i += 1
        else:
            m = word.match(text, i)
            if not m:
                raise TableError(f"unexpected {c!r} at line {line}")
            name, start_line = m.group(0), line
            i = m.end()
            while i < n and text[i] in " \t":
                i += 1
            if i >= n or text[i] != "(":
                raise TableError(f"command {name} at line {line} has no '('")
            i += 1
            args, depth = [], 0
            while True:
                if i >= n:
                    raise TableError(f"command {name} at line {start_line} is not closed")
                c = text[i]
                if c == '"':
                    j = i + 1
                    while text[j] != '"':
                        j += 2 if text[j] == "\\" else 1
                    line += text.count("\n", i, j)
                    args.append(cmake_unescape(text[i + 1:j]))
                    i = j + 1
                elif c == "#":
                    while i < n and text[i] != "\n":
                        i += 1
                elif c.isspace():
                    line += c == "\n"
                    i += 1
                elif c == ")" and depth == 0:
                    i += 1
                    break
                else:
                    j = i
                    while j < n and not text[j].isspace() and text[j] not in '"#':
                        if text[j] == "(":
                            depth += 1
                        elif text[j] == ")":
                            if depth == 0:
                                break
                            depth -= 1
                        j += 1
                    args.append(text[i:j])
                    i = j
            commands.append((name, args, start_line))
    return commands


def cmake_files():
    """tests/fix/lbdem_tests.cmake and the project files it includes, in order."""
    files, pending = [], [FIRST_CMAKE]
    while pending:
        path = pending.pop(0)
        if path in files:
            continue
        files.append(path)
        for name, args, _ in cmake_commands(path.read_text()):
            if name == "include" and args and args[0].startswith("${PROJECT_SOURCE_DIR}/"):
                pending.append(ROOT / args[0][len("${PROJECT_SOURCE_DIR}/"):])
    return files


def deck_tests(files):
    """name -> {expect, patterns, where} for every deck test of the files."""
    tests = {}
    for path in files:
        for name, args, line in cmake_commands(path.read_text()):
            if name not in DECK_FUNCTIONS:
                continue
            where = f"{path.relative_to(ROOT)}:{line}"
            test, expect = args[0], args[DECK_FUNCTIONS[name] + 1]
            if "${" in test or expect not in ("success", "failure"):
                raise TableError(f"{where}: cannot read {name}({' '.join(args[:4])} ...)")
            rest = args[DECK_FUNCTIONS[name] + 2:]
            patterns = []
            if rest and rest[0] == "PATTERNS":
                for a in rest[1:]:
                    if a == "VARS":
                        break
                    patterns.append(a)
            if test in tests:
                raise TableError(f"{where}: test {test} is declared twice")
            tests[test] = {"expect": expect, "patterns": patterns, "where": where}
    return tests


def table_lines(files):
    """The '#:' lines of the files: [(test, phrase, keyword, by_name, where)]."""
    rows = []
    for path in files:
        for number, text in enumerate(path.read_text().splitlines(), 1):
            text = text.strip()
            if not text.startswith("#:"):
                continue
            where = f"{path.relative_to(ROOT)}:{number}"
            fields = [f.strip() for f in text[2:].split("|")]
            if len(fields) not in (3, 4) or not all(fields[:3]) or (len(fields) == 4 and fields[3] != "not by name"):
                raise TableError(f"{where}: a table line is '#: <test> | <bad input> | <keyword> [| not by name]'")
            rows.append((fields[0], fields[1], fields[2], len(fields) == 3, where))
    return rows


# --- patterns as text -------------------------------------------------------

def regex_text(pattern, wildcard="…"):
    """A pattern as the text it matches: escapes resolved, wildcards as `wildcard`."""
    out, i, n = [], 0, len(pattern)
    while i < n:
        c = pattern[i]
        if c == "\\" and i + 1 < n:
            out.append(" " if pattern[i + 1] == "n" else pattern[i + 1])
            i += 2
            continue
        if c == "[":
            j = pattern.index("]", i + 2 if pattern[i + 1:i + 2] == "^" else i + 1)
            i = j + 1
            if i < n and pattern[i] in "*+?":
                i += 1
            out.append(wildcard)
            continue
        if c == "." and i + 1 < n and pattern[i + 1] in "*+":
            out.append(wildcard)
            i += 2
            continue
        if c == "(":
            depth, j = 0, i
            while True:
                depth += {"(": 1, ")": -1}.get(pattern[j], 0)
                if pattern[j] == "\\":
                    j += 1
                elif depth == 0:
                    break
                j += 1
            body, alternatives, depth, start = pattern[i + 1:j], [], 0, 0
            for k, ch in enumerate(body):  # the first alternative at the top level
                depth += {"(": 1, ")": -1}.get(ch, 0)
                if ch == "|" and depth == 0 and (k == 0 or body[k - 1] != "\\"):
                    alternatives.append(body[start:k])
                    start = k + 1
            alternatives.append(body[start:])
            out.append(regex_text(alternatives[0], wildcard))
            i = j + 1
            if i < n and pattern[i] in "?*+":
                i += 1
            continue
        if c in "^$?*+":
            i += 1
            continue
        out.append(c)
        i += 1
    text = re.sub(r"\s+", " ", "".join(out))
    if wildcard:
        text = re.sub(re.escape(wildcard) + r"(\s*" + re.escape(wildcard) + r")+", wildcard, text)
    return text.strip()


def without_numbers(text):
    return re.sub(r"[-+]?\d+(\.\d+)?(e[-+]?\d+)?", "#", text)


def abridged(text, limit=110):
    for prefix in ("ERROR: Fix lb/mbb: ", "WARNING: Fix lb/mbb: "):
        if text.startswith(prefix):
            text = text[len(prefix):]
    if len(text) > limit:
        text = text[:text.rfind(" ", 0, limit)] + " …"
    return text


def shown_pattern(test, outcome):
    patterns = test["patterns"]
    warnings = [p for p in patterns if p.startswith("WARNING")]
    others = [p for p in patterns if not p.startswith("WARNING")]
    chosen = warnings if outcome == "warned" else others or patterns
    return abridged(regex_text(chosen[0])) if chosen else ""


# --- the option parser's unit test -----------------------------------------

CPP_STRING = r'"(?:[^"\\]|\\.)*"'
FRAGMENTS = r"\{\s*(" + CPP_STRING + r"(?:\s*,\s*" + CPP_STRING + r")*)\s*\}"


def cpp_strings(text):
    return [bytes(s[1:-1], "utf-8").decode("unicode_escape") for s in re.findall(CPP_STRING, text)]


def unit_cases():
    """[(label, [fragments])] of tests/test_lbdem_options.cpp's refusals."""
    source = OPTIONS_TEST.read_text()
    base = re.search(r"const std::string base = (" + CPP_STRING + r");", source)
    base = cpp_strings(base.group(1))[0] if base else ""
    cases = []
    term = r"(?:base|" + CPP_STRING + r")"
    for m in re.finditer(r"\bexpect_option_error\(\s*(" + term + r"(?:\s*\+\s*" + term + r")*)\s*,\s*"
                         + FRAGMENTS + r"\s*\)\s*;", source):
        args = "".join(base if t == "base" else cpp_strings(t)[0]
                       for t in re.findall(term, m.group(1)))
        cases.append(("rejects '" + args.strip() + "'", cpp_strings(m.group(2))))
    for m in re.finditer(r"\bexpect_error\(\s*(" + CPP_STRING + r")\s*,.*?" + FRAGMENTS + r"\s*\)\s*;",
                         source, re.S):
        cases.append((cpp_strings(m.group(1))[0], cpp_strings(m.group(2))))
    # The cases as calls: expect_option_error(...) but its definition, expect_error("label", ...).
    calls = len(re.findall(r"(?<!void )\bexpect_option_error\(", source)) + \
        len(re.findall(r"\bexpect_error\(\s*" + CPP_STRING + r"\s*,", source))
    if calls != len(cases):
        raise TableError(f"{OPTIONS_TEST.relative_to(ROOT)}: read {len(cases)} of its {calls} refusal cases")
    return cases


# --- the table ---------------------------------------------------------------

def cell(text):
    return text.replace("|", "\\|")


def build_table():
    files = cmake_files()
    tests = deck_tests(files)
    rows, seen = [], set()
    for test, phrase, keyword, by_name, where in table_lines(files):
        if test not in tests:
            raise TableError(f"{where}: no deck test named {test}")
        if test in seen:
            raise TableError(f"{where}: {test} has two table lines")
        seen.add(test)
        t = tests[test]
        has_warning = any(p.startswith("WARNING") for p in t["patterns"])
        if t["expect"] == "failure":
            outcome = "refused" if by_name else "refused, not by name"
        else:
            if not by_name:
                raise TableError(f"{where}: 'not by name' is for failure tests; {test} expects success")
            outcome = "warned" if has_warning else "accepted on purpose"
        rows.append({"tests": [test], "phrase": phrase, "keyword": keyword, "outcome": outcome,
                     "message": shown_pattern(t, outcome), "patterns": t["patterns"]})
    for test, t in tests.items():
        needs_row = t["expect"] == "failure" or any(p.startswith("WARNING") for p in t["patterns"])
        if needs_row and test not in seen:
            raise TableError(f"{t['where']}: {test} has no table line: add "
                             f"'#: {test} | <bad input> | <keyword>' to tests/fix/lbdem_bad_input_tests.cmake")

    # The option parser's unit test: each case with the deck row showing it,
    # the same message if one does, else the same message but for numbers.
    refused = [r for r in rows if r["outcome"].startswith("refused")]

    def shows(row, fragments, normal):  # every fragment in a pattern, not as part of a longer number
        texts = [normal(regex_text(p, "\0")) for p in row["patterns"]]
        return all(any(re.search(r"(?<![\d.])" + re.escape(normal(f)) + r"(?![\d.])", t) for t in texts)
                   for f in fragments)

    for label, fragments in unit_cases():
        match = next((r for normal in (str, without_numbers) for r in refused if shows(r, fragments, normal)), None)
        if match:
            if "lbdem_options" not in match["tests"]:
                match["tests"].append("lbdem_options")
        else:
            rows.append({"tests": ["lbdem_options"], "phrase": label, "keyword": "(option parser)",
                         "outcome": "refused", "message": abridged(" … ".join(fragments)), "patterns": []})

    rows.sort(key=lambda r: OUTCOMES.index(r["outcome"]))
    count = {o: sum(r["outcome"] == o for r in rows) for o in OUTCOMES}
    summary = (f"**{count['refused']} bad inputs refused by name, {count['warned']} warned, "
               f"{count['accepted on purpose']} accepted on purpose**")
    if count["refused, not by name"]:
        summary += f" (and {count['refused, not by name']} refused without naming the input)"
    lines = [BEGIN, "", summary + ".", "",
             "| test | bad input or fault | engine keyword / command | expected message (abridged) | outcome |",
             "|---|---|---|---|---|"]
    for r in rows:
        names = ", ".join(f"`{t}`" for t in r["tests"])
        message = f"`{cell(r['message'])}`" if r["message"] else ""
        lines.append(f"| {names} | {cell(r['phrase'])} | {cell(r['keyword'])} | {message} | {r['outcome']} |")
    lines += ["", END]
    return "\n".join(lines)


def main(argv):
    check = "--check" in argv[1:]
    try:
        table = build_table()
    except TableError as e:
        print(f"bad_input_table.py: {e}", file=sys.stderr)
        return 1
    text = README.read_text() if README.exists() else ""
    if BEGIN not in text or END not in text:
        print(f"bad_input_table.py: {README.relative_to(ROOT)} has no table markers ({BEGIN} ... {END})",
              file=sys.stderr)
        return 1
    head, rest = text.split(BEGIN, 1)
    new = head + table + rest.split(END, 1)[1]
    if new == text:
        print(f"{README.relative_to(ROOT)}: the bad-input table is up to date")
        return 0
    if check:
        sys.stdout.writelines(difflib.unified_diff(text.splitlines(True), new.splitlines(True),
                                                   "tests/README.md", "from the test definitions"))
        print("bad_input_table.py: the table in tests/README.md is out of date: "
              "run /usr/bin/python3 tests/bad_input_table.py", file=sys.stderr)
        return 1
    README.write_text(new)
    print(f"{README.relative_to(ROOT)}: bad-input table written")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
