#!/usr/bin/env python3
"""Fails when a function body in the given C++ sources is longer than LIMIT lines.

Usage: function_length.py LIMIT FILE...
A function is a brace block at namespace level whose opening line ends a
signature (a ')' before the '{', optionally followed by const/override/an
initializer list); its length is counted from the signature's first line to
the closing brace. Lambdas and blocks inside functions count toward the
function that holds them.
"""
import re
import sys


def strip(text):
    # Comments, strings and character literals cannot open or close blocks.
    text = re.sub(r"//[^\n]*", "", text)
    text = re.sub(r"/\*.*?\*/", lambda m: "\n" * m.group(0).count("\n"), text, flags=re.S)
    text = re.sub(r'R"\((.*?)\)"', lambda m: '""' + "\n" * m.group(0).count("\n"), text, flags=re.S)
    text = re.sub(r'"(\\.|[^"\\\n])*"', '""', text)
    text = re.sub(r"'(\\.|[^'\\\n])'", "''", text)
    return text


def functions(path):
    text = strip(open(path, encoding="utf-8").read())
    depth = 0
    scopes = []  # (kind, start line) per open brace
    line = 1
    last_stmt_end = 0  # index after the last ';', '{' or '}' at the current depth
    for i, c in enumerate(text):
        if c == "\n":
            line += 1
        elif c == "{":
            head = text[last_stmt_end:i]
            enclosing_is_function = any(kind == "function" for kind, _ in scopes)
            is_function = (not enclosing_is_function and re.search(r"\)\s*(const|override|noexcept|final|\s)*"
                                                                  r"(->[^{;]*)?(:[^;{]*)?$", head, re.S)
                           and not re.match(r"\s*(if|for|while|switch|catch)\b", head.strip().split("\n")[-1]))
            lead = len(head) - len(head.lstrip())
            start = line - head[lead:].count("\n")  # the signature's first line
            scopes.append(("function" if is_function else "block", start))
            depth += 1
            last_stmt_end = i + 1
        elif c == "}":
            if scopes:
                kind, start = scopes.pop()
                if kind == "function":
                    yield start, line
            depth -= 1
            last_stmt_end = i + 1
        elif c == ";":
            last_stmt_end = i + 1


def main():
    limit = int(sys.argv[1])
    bad = []
    for path in sys.argv[2:]:
        for start, end in functions(path):
            if end - start + 1 > limit:
                bad.append(f"{path}:{start}: a function of {end - start + 1} lines (at most {limit})")
    for b in bad:
        print(b, file=sys.stderr)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
